// Derivatives of the contact rows' velocities and accelerations, and of the contact forces' joint torques (R1–R4).
#include "contact_row_derivatives.hpp"

#include "heeltoe/model/joint_calc.hpp"
#include "heeltoe/spatial/motion.hpp"

namespace heeltoe::detail {

namespace {

// Linear velocity at the world point p of a twist t given in W.
Vector3 at_point(const Vector6& t, const Vector3& p) { return t.tail<3>() + t.head<3>().cross(p); }

// A row's world directions (R5): r = linear·(point quantity) + angular·(angular quantity); ∂C/∂q_j = linear·∂p +
// position_angular·s_ω; the angular direction moves by angular_change s_ω and the force column's moment direction
// by torque_change s_ω (a line's b row; zero otherwise).
struct RowGeometry {
  Vector3 linear = Vector3::Zero(), angular = Vector3::Zero(), position_angular = Vector3::Zero();
  Matrix3 angular_change = Matrix3::Zero(), torque_change = Matrix3::Zero();
  bool moves = false;   // the angular direction depends on q (a line's b row)
};

// The sagittal rows: world z (Normal), x (Tangential) of the point, y (Angle) of the rotation; ∂C/∂q = J.
RowGeometry sagittal_geometry(RowKind kind) {
  RowGeometry g;
  if (kind == RowKind::Normal) g.linear = Vector3::UnitZ();
  if (kind == RowKind::Tangential) g.linear = Vector3::UnitX();
  if (kind == RowKind::Angle) g.angular = g.position_angular = Vector3::UnitY();
  return g;
}

// A spatial row (spatial_rows.cpp's table) at the contact's placement, with its position gradient and, for a
// line's rotation row, the change of its directions (R5).
RowGeometry spatial_geometry(const Contact& c, RowKind kind, const Transform& body, const ContactState& state,
                             const Ground& ground) {
  RowGeometry g;
  const Vector3 p = body.act_point(c.placement.translation);
  const GroundPlane& plane = ground.plane_under(p);
  const Vector3 n = plane.normal(), t1 = plane.tangent1(), t2 = plane.tangent2();
  const Matrix3 rotation = body.rotation * c.placement.rotation;
  const Vector3 x = rotation.col(0), z = rotation.col(2);
  switch (kind) {
    case RowKind::Normal: g.linear = n; break;
    case RowKind::Tangential: g.linear = t1; break;
    case RowKind::Tangential2: g.linear = t2; break;
    case RowKind::Roll: g.angular = t1, g.position_angular = z.cross(t1.cross(n)); break;
    case RowKind::Yaw: {
      const double c1 = t1.dot(x), c2 = t2.dot(x);
      g.angular = n, g.position_angular = x.cross(Vector3((c1 * t2 - c2 * t1) / (c1 * c1 + c2 * c2)));
      break;
    }
    case RowKind::Pitch:
      if (c.kind == ContactKind::Sole) {
        g.angular = t2, g.position_angular = z.cross(t2.cross(n));
        break;
      } else {
        // A line: b = n × e, e = P x_s / |P x_s| (R5).
        const Matrix3 projector = Matrix3::Identity() - n * n.transpose();
        const Vector3 projected = projector * x, e = projected.normalized();
        const Matrix3 edge_change = (Matrix3::Identity() - e * e.transpose()) * projector * (-skew(x)) / projected.norm();
        const Vector3 u = state.mode == ContactMode::Sticking ? Vector3::Zero() : state.slip;
        const double friction = ground.friction(p.x());
        g.angular = n.cross(e), g.position_angular = n.cross(x);
        g.angular_change = skew(n) * edge_change;
        g.torque_change = g.angular_change + friction * n * u.cross(n).transpose() * edge_change;
        g.moves = true;
        break;
      }
    case RowKind::Angle: break;
  }
  return g;
}

RowGeometry row_geometry(const Contact& c, RowKind kind, const Transform& body, const ContactState& state,
                         const Ground& ground) {
  return c.spatial() ? spatial_geometry(c, kind, body, state, ground) : sagittal_geometry(kind);
}

}  // namespace

ContactRowDerivatives::ContactRowDerivatives(const Model& model, int max_rows) : model_(model) {
  const int nv = model.nv(), rows = std::max(1, max_rows);
  velocity_dq.setZero(rows, nv);
  acceleration_dq.setZero(rows, nv);
  acceleration_dv.setZero(rows, nv);
  position_dq.setZero(rows, nv);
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

void ContactRowDerivatives::row_derivatives(const Data& data, const ContactSet& contacts, const ContactModes& modes,
                                            const Ground& ground, int rows, const int* row_contact,
                                            const RowKind* row_kind) {
  for (int r = 0; r < rows; ++r) {
    const Contact& c = contacts[row_contact[r]];
    const int b = c.body;
    const Vector3 p = data.body_placement[b].act_point(c.placement.translation);
    const RowGeometry g = row_geometry(c, row_kind[r], data.body_placement[b], modes[row_contact[r]], ground);
    const Vector6& vb = velocity_[b];
    const Vector6& ab = acceleration_[b];
    const Vector3 wb = vb.head<3>(), vp = at_point(vb, p);
    velocity_dq.row(r).setZero();
    acceleration_dq.row(r).setZero();
    acceleration_dv.row(r).setZero();
    position_dq.row(r).setZero();
    const int n = support_path(b);
    for (int i = 0; i < n; ++i) {
      const int j = path_[i], body = coordinate_body_[j], parent = model_.parent(body);
      const Vector6 s = motion_.col(j);
      const Vector6 dv_total = vb - velocity_[parent];   // ΔV
      const Vector3 dp = at_point(s, p);
      // ∂/∂q_j (R1, R2), then v_p and a_p by the product rule; a line's moving b adds (∂b)·ω and (∂b)·α (R5).
      const Vector6 dv = cross_motion(s, dv_total);
      const Vector6 da = cross_motion(s, ab - acceleration_[parent]) -
                         cross_motion(cross_motion(s, velocity_[parent]), dv_total);
      const Vector3 dvp = at_point(dv, p) + wb.cross(dp);
      const Vector3 dap = at_point(da, p) + ab.head<3>().cross(dp) + dv.head<3>().cross(vp) + wb.cross(dvp);
      velocity_dq(r, j) = g.linear.dot(dvp) + g.angular.dot(dv.head<3>());
      acceleration_dq(r, j) = g.linear.dot(dap) + g.angular.dot(da.head<3>());
      position_dq(r, j) = g.linear.dot(dp) + g.position_angular.dot(s.head<3>());
      if (g.moves) {
        const Vector3 db = g.angular_change * s.head<3>();
        velocity_dq(r, j) += db.dot(wb);
        acceleration_dq(r, j) += db.dot(ab.head<3>());
      }
      // ∂/∂v_j (R3): ∂V = S_j, ∂v_p = S_j at p.
      const Vector6 dav = cross_motion(velocity_[body], s) + dv;
      const Vector3 dapv = at_point(dav, p) + wb.cross(dp) + s.head<3>().cross(vp);
      acceleration_dv(r, j) = g.linear.dot(dapv) + g.angular.dot(dav.head<3>());
    }
  }
}

void ContactRowDerivatives::torque_derivative(const Data& data, const ContactSet& contacts, const ContactModes& modes,
                                              const Ground& ground, const std::vector<ContactForce>& forces,
                                              int rows, const int* row_contact, const RowKind* row_kind,
                                              const double* multipliers) {
  torque_dq.setZero();
  for (int ci = 0; ci < contacts.size(); ++ci) {
    const ContactForce& force = forces[ci];
    if (!force.active) continue;
    const Contact& c = contacts[ci];
    const Vector3 p = data.body_placement[c.body].act_point(c.placement.translation);
    // The world force f and moment at p: a spatial contact's from its rows, a sagittal one's from x, z and pitch.
    const Vector3 f = c.spatial() ? force.force : Vector3(force.tangential, 0.0, force.normal);
    const Vector3 moment = c.spatial() ? force.torque : Vector3(0.0, force.moment, 0.0);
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
  // (R5): a line's moment direction turns with the body, at fixed multiplier.
  for (int r = 0; r < rows; ++r) {
    const Contact& c = contacts[row_contact[r]];
    if (!c.spatial() || c.kind != ContactKind::Line || row_kind[r] != RowKind::Pitch) continue;
    const RowGeometry g = row_geometry(c, row_kind[r], data.body_placement[c.body], modes[row_contact[r]], ground);
    const int n = support_path(c.body);
    for (int jj = 0; jj < n; ++jj) {
      const int j = path_[jj];
      const Vector3 turn = multipliers[r] * (g.torque_change * motion_.col(j).head<3>());
      for (int kk = 0; kk < n; ++kk) torque_dq(path_[kk], j) += motion_.col(path_[kk]).head<3>().dot(turn);
    }
  }
}

}  // namespace heeltoe::detail
