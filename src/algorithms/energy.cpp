// Energies and momentum, summed body by body.
#include "heeltoe/algorithms/energy.hpp"

#include "heeltoe/algorithms/kinematics.hpp"

namespace heeltoe {

double kinetic_energy(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) {
  check_vector(q, model.nq(), "q", "kinetic_energy");
  check_vector(v, model.nv(), "v", "kinetic_energy");
  forward_kinematics(model, data, q, v);
  return kinetic_energy_from_kinematics(model, data);
}

double kinetic_energy_from_kinematics(const Model& model, const Data& data) {
  double t = 0.0;
  for (int b = 1; b < model.nbodies(); ++b) t += model.body_inertia(b).kinetic_energy(data.body_velocity[b]);
  return t;
}

double potential_energy(const Model& model, Data& data, ConstVectorRef q) {
  check_vector(q, model.nq(), "q", "potential_energy");
  forward_kinematics(model, data, q);
  return potential_energy_from_kinematics(model, data);
}

double potential_energy_from_kinematics(const Model& model, const Data& data) {
  double e = 0.0;
  for (int b = 1; b < model.nbodies(); ++b) {
    const Inertia& in = model.body_inertia(b);
    e -= in.mass * model.gravity().dot(data.body_placement[b].act_point(in.com));
  }
  return e;
}

Vector6 total_momentum(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) {
  check_vector(q, model.nq(), "q", "total_momentum");
  check_vector(v, model.nv(), "v", "total_momentum");
  forward_kinematics(model, data, q, v);
  Vector6 h = Vector6::Zero();
  for (int b = 1; b < model.nbodies(); ++b)
    h += data.body_placement[b].act_force(model.body_inertia(b).momentum(data.body_velocity[b]));
  return h;
}

}  // namespace heeltoe
