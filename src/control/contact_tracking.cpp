// Contact-consistent tracking of a whole-body reference (control/contact_tracking.hpp).
#include "heeltoe/control/contact_tracking.hpp"

#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "heeltoe/core/error.hpp"

namespace heeltoe {

ContactTrackingController::ContactTrackingController(const Model& model, const ContactSet& contacts,
                                                     const Ground& ground, const MotionReference& reference,
                                                     const PdGains& gains, const DriftControl& drift)
    : model_(model),
      ground_(ground),
      reference_(reference),
      gains_(gains),
      dynamics_(model, contacts, drift),
      q_ref_(model.nq()),
      v_ref_(model.nv()),
      a_ref_(model.nv()),
      desired_(model.nv()) {
  const int nv = model.nv();
  if (gains.kp.size() != nv || gains.kv.size() != nv)
    throw ArgumentError("ContactTrackingController: gains must have nv = " + std::to_string(nv) + " entries");
  for (int i = 0; i < nv; ++i)
    if (!(gains.kp[i] >= 0.0) || !(gains.kv[i] >= 0.0) || !std::isfinite(gains.kp[i]) ||
        !std::isfinite(gains.kv[i]))
      throw ArgumentError("ContactTrackingController: gain of velocity coordinate " + std::to_string(i) +
                          " is negative or not finite");
}

void ContactTrackingController::torque(double t, ConstVectorRef q, ConstVectorRef v, const ContactSensors& sensors,
                                       Data& workspace, Eigen::Ref<VectorX> tau) {
  reference_.evaluate(t, q_ref_, v_ref_, a_ref_);
  // The error q_ref ⊖ q: the base's in its own frame, then the joints'.
  const Eigen::Quaterniond r(q[6], q[3], q[4], q[5]), r_ref(q_ref_[6], q_ref_[3], q_ref_[4], q_ref_[5]);
  const Eigen::AngleAxisd turn(r.conjugate() * r_ref);
  desired_.head<3>() = turn.angle() * turn.axis();
  desired_.segment<3>(3) = r.conjugate() * Vector3(q_ref_.head<3>() - q.head<3>());
  desired_.tail(model_.nv() - 6) = q_ref_.tail(model_.nq() - 7) - q.tail(model_.nq() - 7);
  // q̈_d = q̈_ref + K_d (q̇_ref − q̇) + K_p e.
  desired_ = a_ref_ + gains_.kv.cwiseProduct(v_ref_ - v) + gains_.kp.cwiseProduct(desired_);
  tau = dynamics_.torque(workspace, q, v, desired_, sensors.committed, ground_);
}

}  // namespace heeltoe
