// Pinocchio oracle for spatial contacts: heeltoe's KKT solve of a floating robot with both feet flat and sticking
// (two spatial soles, six rows each) against Pinocchio's constraintDynamics with two 6-D contacts, its proximal
// settings exact (tests/oracle/pinocchio_contact_reference.py writes the reference).
//
//   heeltoe_contact_oracle_check <reference-file> <urdf>
//
// Accelerations and each foot's wrench (world axes at the foot frame) are compared with ‖x − y‖∞ / (1 + ‖y‖∞) ≤ 1e-9,
// and so are the derivatives (Pinocchio's computeConstraintDynamicsDerivatives, the reference's version 2):
// ConstrainedDynamicsDerivatives' ∂q̈/∂(q, v, τ), and each foot's wrench derivative from its rows' ∂λ (on flat ground
// the six rows of a sticking sole are its world wrench components). Pinocchio has no joint damping: heeltoe gets
// τ + D v, so its ∂/∂v compares as ∂/∂v + (∂/∂τ) D.
// Without a reference file the program exits with 77 (ctest: skipped).
#include <cmath>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "heeltoe/heeltoe.hpp"
#include "heeltoe/contact/constrained_dynamics.hpp"
#include "heeltoe/contact/constrained_dynamics_derivatives.hpp"

using namespace heeltoe;

namespace {

constexpr double kTolerance = 1e-9;

// Reads `keyword` then n numbers.
bool read_vector(std::istream& in, const std::string& keyword, int n, VectorX& out) {
  std::string word;
  if (!keyword.empty() && (!(in >> word) || word != keyword)) return false;
  if (keyword.empty() && n == 0) n = 6;   // a wrench: six numbers after its name
  out.resize(n);
  for (int i = 0; i < n; ++i)
    if (!(in >> out[i])) return false;
  return true;
}

// The wrench component ([moment; force], world axes) that a sticking sole's row on flat ground is.
int wrench_component(RowKind kind) {
  switch (kind) {
    case RowKind::Roll: return 0;
    case RowKind::Pitch: return 1;
    case RowKind::Yaw: return 2;
    case RowKind::Tangential: return 3;
    case RowKind::Tangential2: return 4;
    default: return 5;   // Normal
  }
}

double error(const MatrixX& x, const MatrixX& y) {
  return (x - y).cwiseAbs().maxCoeff() / (1.0 + y.cwiseAbs().maxCoeff());
}

int check(const std::string& path, const std::string& urdf) {
  std::ifstream in(path);
  if (!in) {
    std::cout << "no contact oracle reference '" << path << "': skipped\n";
    return 77;
  }
  UrdfOptions options;
  options.mimic_as_independent = true;   // Talos' grippers, as Pinocchio loads them
  Model model = load_urdf(urdf, Base::Floating, options);
  model.set_gravity(Vector3(0.0, 0.0, -9.81));
  Data data(model);
  std::string word;
  int version = 0, nv = 0, ncoords = 0, nfeet = 0, samples = 0;
  in >> word >> version;
  if (word != "heeltoe-contact-oracle" || version != 2) throw std::runtime_error(path + ": not a contact reference");
  in >> word >> nv >> word >> ncoords;
  std::vector<std::string> coords(ncoords), feet;
  for (std::string& c : coords) in >> c;
  in >> word >> nfeet;
  feet.resize(nfeet);
  for (std::string& f : feet) in >> f;
  in >> word >> samples;
  if (!in || nv != model.nv() || nfeet != 2) throw std::runtime_error(path + ": header does not match the model");
  // The file's coordinate order → heeltoe's (base first, then joints by name).
  std::vector<int> q_of(ncoords), v_of(ncoords);
  for (int j = 0; j < ncoords; ++j) q_of[j] = model.q_index(coords[j]), v_of[j] = model.v_index(coords[j]);
  auto to_q = [&](const VectorX& x) {
    VectorX q(model.nq());
    q.head<7>() = x.head<7>();
    for (int j = 0; j < ncoords; ++j) q[q_of[j]] = x[7 + j];
    return q;
  };
  auto to_v = [&](const VectorX& x) {
    VectorX v(model.nv());
    v.head<6>() = x.head<6>();
    for (int j = 0; j < ncoords; ++j) v[v_of[j]] = x[6 + j];
    return v;
  };
  ContactSet set;
  std::vector<int> sole;
  for (const std::string& f : feet) sole.push_back(set.add_sole_rectangle(model, f, f, -0.1, 0.1, -0.065, 0.065));
  ConstrainedDynamics solver(model, set);
  ConstrainedDynamicsDerivatives derivatives(model, set);
  // A file matrix (rows × nv, row-major, file v order) → heeltoe's order (rows in v order too when `v_rows`).
  auto file_index = [&](int i) { return i < 6 ? i : v_of[i - 6]; };
  auto to_matrix = [&](const VectorX& flat, int rows, bool v_rows) {
    MatrixX out(rows, nv);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < nv; ++c) out(v_rows ? file_index(r) : r, file_index(c)) = flat[r * nv + c];
    return out;
  };
  double worst_acceleration = 0.0, worst_wrench = 0.0, worst_derivative = 0.0, worst_wrench_derivative = 0.0;
  for (int s = 0; s < samples; ++s) {
    VectorX q, v, tau, ddq;
    if (!(in >> word >> word && read_vector(in, "q", model.nq(), q) && read_vector(in, "v", nv, v) &&
          read_vector(in, "tau", nv, tau) && read_vector(in, "ddq", nv, ddq)))
      throw std::runtime_error(path + ": sample " + std::to_string(s) + " is cut short");
    q = to_q(q), v = to_v(v), tau = to_v(tau), ddq = to_v(ddq);
    ContactModes modes = set.all_off();
    for (int i : sole) modes[i] = ContactState::sticking_at(Vector3::Zero());
    // Pinocchio has no joint damping: give heeltoe τ + D q̇, so that the damping cancels.
    const VectorX& a = solver.solve(data, q, v, tau + model.damping().cwiseProduct(v), modes, Ground());
    worst_acceleration = std::max(worst_acceleration, error(a, ddq));
    for (int f = 0; f < nfeet; ++f) {
      std::string name;
      VectorX wrench;
      if (!(in >> word >> name) || word != "wrench" || name != feet[f] || !read_vector(in, "", 0, wrench))
        throw std::runtime_error(path + ": sample " + std::to_string(s) + " lacks the wrench of " + feet[f]);
      VectorX mine(6);
      mine << solver.force(sole[f]).torque, solver.force(sole[f]).force;
      worst_wrench = std::max(worst_wrench, error(mine, wrench));
    }
    // The derivatives: ∂q̈ first, then each foot's ∂wrench from its rows' ∂λ.
    const VectorX tau_damped = tau + model.damping().cwiseProduct(v);
    derivatives.compute(data, q, v, tau_damped, modes, Ground());
    const MatrixX damping = model.damping().asDiagonal();
    const MatrixX mine_a[3] = {derivatives.acceleration_dq(),
                               derivatives.acceleration_dv() + derivatives.acceleration_dtau() * damping,
                               derivatives.acceleration_dtau()};
    const MatrixX mine_l[3] = {derivatives.multipliers_dq(),
                               derivatives.multipliers_dv() + derivatives.multipliers_dtau() * damping,
                               derivatives.multipliers_dtau()};
    for (int which = 0; which < 3; ++which) {
      VectorX flat;
      if (!read_vector(in, which == 0 ? "ddq_dq" : which == 1 ? "ddq_dv" : "ddq_dtau", nv * nv, flat))
        throw std::runtime_error(path + ": sample " + std::to_string(s) + " lacks the acceleration derivatives");
      worst_derivative = std::max(worst_derivative, error(mine_a[which], to_matrix(flat, nv, true)));
    }
    for (int f = 0; f < nfeet; ++f) {
      MatrixX mine[3];
      for (MatrixX& x : mine) x.setZero(6, nv);
      for (int r = 0; r < derivatives.rows(); ++r) {
        if (derivatives.solver().row_contact(r) != sole[f]) continue;
        const int k = wrench_component(derivatives.solver().row_kind(r));
        for (int which = 0; which < 3; ++which) mine[which].row(k) = mine_l[which].row(r);
      }
      for (int which = 0; which < 3; ++which) {
        std::string name;
        VectorX flat;
        if (!(in >> word >> name) || name != feet[f] || !read_vector(in, "", 6 * nv, flat))
          throw std::runtime_error(path + ": sample " + std::to_string(s) + " lacks the wrench derivatives of " +
                                   feet[f]);
        worst_wrench_derivative = std::max(worst_wrench_derivative, error(mine[which], to_matrix(flat, 6, false)));
      }
    }
  }
  std::cout << samples << " samples of two feet flat and sticking; worst error: acceleration " << worst_acceleration
            << ", wrenches " << worst_wrench << "; derivatives: acceleration " << worst_derivative << ", wrenches "
            << worst_wrench_derivative << " (required " << kTolerance << ")\n";
  return samples > 0 && worst_acceleration <= kTolerance && worst_wrench <= kTolerance &&
                 worst_derivative <= kTolerance && worst_wrench_derivative <= kTolerance
             ? 0
             : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: heeltoe_contact_oracle_check <reference-file> <urdf>\n";
    return 2;
  }
  try {
    return check(argv[1], argv[2]);
  } catch (const std::exception& e) {
    std::cerr << "heeltoe_contact_oracle_check: " << e.what() << "\n";
    return 1;
  }
}
