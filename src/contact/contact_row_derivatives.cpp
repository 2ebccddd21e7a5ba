// Derivatives of the contact rows' velocities and accelerations, and of the contact forces' joint torques (R1–R4).
#include "contact_row_derivatives.hpp"

#include "heeltoe/model/joint_calc.hpp"
#include "heeltoe/spatial/motion.hpp"

namespace heeltoe::detail {

namespace {

// Linear velocity at the world point p of a twist t given in W.
Vector3 at_point(const Vector6& t, const Vector3& p) { return t.tail<3>() + t.head<3>().cross(p); }

// The world component a row reads: z (Normal), x (Tangential) of a point's linear quantity, y (Angle) of the angular.
double row_component(RowKind kind, const Vector3& linear, const Vector3& angular) {
  switch (kind) {
    case RowKind::Normal: return linear.z();
    case RowKind::Tangential: return linear.x();
    case RowKind::Angle: return angular.y();
  }
  return 0.0;
}

}  // namespace

ContactRowDerivatives::ContactRowDerivatives(const Model& model, int max_rows) : model_(model) {
  const int nv = model.nv(), rows = std::max(1, max_rows);
  velocity_dq.setZero(rows, nv);
  acceleration_dq.setZero(rows, nv);
  acceleration_dv.setZero(rows, nv);
  torque_dq.setZero(nv, nv);
  motion_.setZero(6, nv);
  velocity_.assign(model.nbodies(), Vector6::Zero());
  acceleration_.assign(model.nbodies(), Vector6::Zero());
  coordinate_body_.assign(nv, 0);
  for (int b = 1; b < model.nbodies(); ++b)
    for (int k = 0; k < model.joint_nv(b); ++k) coordinate_body_[model.v_index(b) + k] = b;
  path_.assign(nv, 0);
}

void ContactRowDerivatives::compute_motion(const Data& data, ConstVectorRef v, ConstVectorRef a) {
  // V_b = V_λ + Σ S q̇, A_b = A_λ + Σ S q̈ + V_b × Σ S q̇ (RBDA Eq. 5.7–5.8 in a fixed frame, Ṡ = V_b × S).
  for (int b = 1; b < model_.nbodies(); ++b) {
    const Transform& x = data.body_placement[b];
    const int iv = model_.v_index(b);
    Vector6 sv = Vector6::Zero(), sa = Vector6::Zero();
    for (int k = 0; k < model_.joint_nv(b); ++k) {
      const Vector6 s = joint_motion_column_moved(model_, b, k, x.rotation, x.translation);
      motion_.col(iv + k) = s;
      sv += s * v[iv + k];
      sa += s * a[iv + k];
    }
    const int p = model_.parent(b);
    velocity_[b] = velocity_[p] + sv;
    acceleration_[b] = acceleration_[p] + sa + cross_motion(velocity_[b], sv);
  }
}

int ContactRowDerivatives::support_path(int b) {
  // Bodies from b up to the root, then their coordinates root first.
  int n = 0;
  for (int body = b; body > 0; body = model_.parent(body)) n += model_.joint_nv(body);
  int end = n;
  for (int body = b; body > 0; body = model_.parent(body)) {
    const int nvb = model_.joint_nv(body);
    end -= nvb;
    for (int k = 0; k < nvb; ++k) path_[end + k] = model_.v_index(body) + k;
  }
  return n;
}

void ContactRowDerivatives::row_derivatives(const Data& data, const ContactSet& contacts, int rows,
                                            const int* row_contact, const RowKind* row_kind) {
  for (int r = 0; r < rows; ++r) {
    const Contact& c = contacts[row_contact[r]];
    const int b = c.body;
    const Vector3 p = data.body_placement[b].act_point(c.placement.translation);
    const Vector6& vb = velocity_[b];
    const Vector6& ab = acceleration_[b];
    const Vector3 wb = vb.head<3>(), vp = at_point(vb, p);
    velocity_dq.row(r).setZero();
    acceleration_dq.row(r).setZero();
    acceleration_dv.row(r).setZero();
    const int n = support_path(b);
    for (int i = 0; i < n; ++i) {
      const int j = path_[i], body = coordinate_body_[j], parent = model_.parent(body);
      const Vector6 s = motion_.col(j);
      const Vector6 dv_total = vb - velocity_[parent];   // ΔV
      const Vector3 dp = at_point(s, p);
      // ∂/∂q_j (R1, R2), then v_p and a_p by the product rule.
      const Vector6 dv = cross_motion(s, dv_total);
      const Vector6 da = cross_motion(s, ab - acceleration_[parent]) -
                         cross_motion(cross_motion(s, velocity_[parent]), dv_total);
      const Vector3 dvp = at_point(dv, p) + wb.cross(dp);
      const Vector3 dap = at_point(da, p) + ab.head<3>().cross(dp) + dv.head<3>().cross(vp) + wb.cross(dvp);
      velocity_dq(r, j) = row_component(row_kind[r], dvp, dv.head<3>());
      acceleration_dq(r, j) = row_component(row_kind[r], dap, da.head<3>());
      // ∂/∂v_j (R3): ∂V = S_j, ∂v_p = S_j at p.
      const Vector6 dav = cross_motion(velocity_[body], s) + dv;
      const Vector3 dapv = at_point(dav, p) + wb.cross(dp) + s.head<3>().cross(vp);
      acceleration_dv(r, j) = row_component(row_kind[r], dapv, dav.head<3>());
    }
  }
}

void ContactRowDerivatives::torque_derivative(const Data& data, const ContactSet& contacts,
                                              const std::vector<ContactForce>& forces) {
  torque_dq.setZero();
  for (int ci = 0; ci < contacts.size(); ++ci) {
    const ContactForce& force = forces[ci];
    if (!force.active) continue;
    const Contact& c = contacts[ci];
    const Vector3 p = data.body_placement[c.body].act_point(c.placement.translation);
    const Vector3 f(force.tangential, 0.0, force.normal), moment(0.0, force.moment, 0.0);
    Vector6 wrench;   // F in W: (n + p × f; f)
    wrench << moment + p.cross(f), f;
    const int n = support_path(c.body);
    // (R4): column j (the moving coordinate) against every row k of the path.
    for (int jj = 0; jj < n; ++jj) {
      const int j = path_[jj];
      const Vector6 s = motion_.col(j);
      const Vector3 lever = at_point(s, p).cross(f);
      for (int kk = 0; kk < n; ++kk) {
        const int k = path_[kk];
        const Vector6 sk = motion_.col(k);
        double value = sk.head<3>().dot(lever);
        if (coordinate_body_[k] >= coordinate_body_[j]) value += cross_motion(s, sk).dot(wrench);
        torque_dq(k, j) += value;
      }
    }
  }
}

}  // namespace heeltoe::detail
