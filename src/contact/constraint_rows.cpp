// Internal constraint-row assembly for the reset-time functions.
#include "constraint_rows.hpp"

#include <cmath>
#include <set>

#include "heeltoe/algorithms/jacobian.hpp"
#include "heeltoe/algorithms/kinematics.hpp"
#include "heeltoe/contact/contact_kinematics.hpp"
#include "heeltoe/core/error.hpp"

namespace heeltoe::detail {

int assemble_constraint_rows(const Model& model, const Data& data, ConstVectorRef v, bool with_bias,
                             const ContactSet& contacts, const ContactModes& modes, const Ground& ground,
                             RowBuffers out) {
  const int capacity = static_cast<int>(out.jacobian.rows());
  int r = 0;
  for (int i = 0; i < contacts.size(); ++i) {
    const ContactState& state = modes[i];
    if (!state.active()) continue;
    const Contact& c = contacts[i];
    if (r + contacts.rows(i, state.mode) > capacity)
      throw SolverError("constraint rows: more than " + std::to_string(capacity) + " active rows (" +
                        contacts.describe(modes) + ")");
    if (c.spatial()) {
      r = assemble_spatial_rows(model, data, v, with_bias, c, i, state, ground, out, r);
      continue;
    }
    const Transform& body = data.body_placement[c.body];
    const Vector3 p = body.act_point(c.placement.translation);
    const SoleFriction friction = contact_friction(c, body, ground);
    const bool sole = c.kind == ContactKind::Sole, sticking = state.mode == ContactMode::Sticking;
    // Translational rows at the point (Point) or the sole frame origin (Sole): J = [J_x; J_z], γ = J̇ q̇ (a sole's
    // point bias comes with its pitch bias, from one pass over the path).
    point_jacobian_from_kinematics(model, data, c.body, c.placement.translation, out.point_jacobian);
    Vector6 frame_bias = Vector6::Zero();
    Vector3 gamma = Vector3::Zero();
    if (with_bias) {
      if (sole) frame_bias = frame_bias_acceleration(model, data, v, c.frame);
      gamma = sole ? Vector3(frame_bias.tail<3>()) : point_bias_acceleration(model, data, v, c.body, c.placement.translation);
    }
    auto row = [&](RowKind kind, double coefficient, double bias, double position) {
      out.bias[r] = bias;
      out.position[r] = position;
      out.contact[r] = i;
      out.kind[r] = kind;
      out.friction[r] = coefficient;
      ++r;
    };
    // Normal row: z − h(x) = 0 (Eq. 9); a sliding contact's force column carries friction −s K j_t (Eq. 10–11).
    out.jacobian.row(r) = out.point_jacobian.row(2);
    out.force_jacobian.row(r) = out.point_jacobian.row(2);
    if (!sticking) out.force_jacobian.row(r) -= (state.slip_direction * friction.normal) * out.point_jacobian.row(0);
    row(RowKind::Normal, friction.normal, gamma.z(), p.z() - ground.height(p.x()));
    // Tangential row (sticking): x − anchor_x = 0.
    if (sticking) {
      out.jacobian.row(r) = out.point_jacobian.row(0);
      out.force_jacobian.row(r) = out.point_jacobian.row(0);
      row(RowKind::Tangential, 0.0, gamma.x(), p.x() - state.anchor_x);
    }
    // Angle row (sole): pitch of the sole frame = 0 (Eq. 14, C₂); its multiplier is the sole moment (Eq. 15–16).
    if (sole) {
      frame_jacobian_from_kinematics(model, data, c.frame, ReferenceFrame::World, out.frame_jacobian);
      out.jacobian.row(r) = out.frame_jacobian.row(1);
      out.force_jacobian.row(r) = out.frame_jacobian.row(1);
      // A sole across two grounds: its moment carries friction too (−s b j_t).
      if (!sticking && friction.moment != 0.0)
        out.force_jacobian.row(r) -= (state.slip_direction * friction.moment) * out.point_jacobian.row(0);
      row(RowKind::Angle, friction.moment, frame_bias[1], pitch_angle(body.rotation * c.placement.rotation));
    }
  }
  return r;
}

ConstraintRows constraint_rows(const Model& model, const Data& data, const ContactSet& contacts,
                               const ContactModes& modes, const Ground& ground) {
  const int nv = model.nv();
  int m = 0;
  for (int i = 0; i < contacts.size(); ++i) m += contacts.rows(i, modes[i].mode);
  ConstraintRows rows;
  rows.jacobian.setZero(m, nv);
  rows.force_jacobian.setZero(m, nv);
  rows.bias.setZero(m);
  rows.position.setZero(m);
  rows.contact.assign(m, -1);
  rows.kind.assign(m, RowKind::Normal);
  rows.friction.assign(m, 0.0);
  rows.force.assign(m, Vector3::Zero());
  rows.torque.assign(m, Vector3::Zero());
  Matrix3X pj(3, nv);
  Matrix6X fj(6, nv);
  const VectorX no_velocity = VectorX::Zero(nv);
  assemble_constraint_rows(model, data, no_velocity, false, contacts, modes, ground,
                           {rows.jacobian, rows.force_jacobian, rows.bias, rows.position, rows.contact.data(),
                            rows.kind.data(), rows.friction.data(), rows.force.data(), rows.torque.data(), pj, fj});
  return rows;
}

std::string dependent_contacts(const MatrixX& a, const std::vector<int>& row_contact, const ContactSet& contacts,
                               double tolerance) {
  Eigen::FullPivLU<MatrixX> lu(a.transpose());
  lu.setThreshold(tolerance);
  const MatrixX kernel = lu.kernel();
  std::set<int> involved;
  for (int k = 0; k < kernel.cols(); ++k) {
    const double scale = kernel.col(k).cwiseAbs().maxCoeff();
    for (int r = 0; r < kernel.rows(); ++r)
      if (scale > 0.0 && std::abs(kernel(r, k)) > 1e-8 * scale) involved.insert(row_contact[r]);
  }
  std::string names;
  for (int i : involved) names += (names.empty() ? "'" : ", '") + contacts[i].name + "'";
  return names.empty() ? "(not identified)" : names;
}

SoleFriction contact_friction(const Contact& c, const Transform& body, const Ground& ground) {
  if (c.kind != ContactKind::Sole) return {ground.friction(body.act_point(c.placement.translation).x()), 0.0};
  return sole_friction(ground.friction(body.act_point(c.heel_point()).x()),
                       ground.friction(body.act_point(c.toe_point()).x()), c.heel, c.toe);
}

void fill_contact_forces(const ContactSet& contacts, const ContactModes& modes, int rows, const int* row_contact,
                         const RowKind* row_kind, const double* row_friction, const Vector3* row_force,
                         const Vector3* row_torque, const double* multipliers, std::vector<ContactForce>& forces,
                         std::vector<double>& moment_friction) {
  // Row by row: the multipliers and the coefficients of each contact's friction bound; spatial rows add their
  // wrench to the contact's.
  for (ContactForce& f : forces) f = ContactForce();
  for (double& b : moment_friction) b = 0.0;
  for (int r = 0; r < rows; ++r) {
    const int i = row_contact[r];
    ContactForce& f = forces[i];
    f.active = true;
    if (contacts[i].spatial()) {
      f.force += multipliers[r] * row_force[r];
      f.torque += multipliers[r] * row_torque[r];
      if (row_kind[r] == RowKind::Normal) {
        f.normal = multipliers[r];
        f.friction = row_friction[r];
      } else if (row_kind[r] == RowKind::Tangential || row_kind[r] == RowKind::Tangential2) {
        f.tangential = std::hypot(f.tangential, multipliers[r]);
      }
      continue;
    }
    switch (row_kind[r]) {
      case RowKind::Normal:
        f.normal = multipliers[r];
        f.friction = row_friction[r];
        break;
      case RowKind::Tangential: f.tangential = multipliers[r]; break;
      case RowKind::Angle:
        f.moment = multipliers[r];
        moment_friction[i] = row_friction[r];
        break;
      default: break;
    }
  }
  // Per contact: the friction bound (Eq. 10–11), and a sole's heel and toe forces (Eq. 19); a spatial sliding
  // contact's |f_t| = K λ_n.
  for (int i = 0; i < contacts.size(); ++i) {
    ContactForce& f = forces[i];
    if (!f.active) continue;
    if (contacts[i].spatial()) {
      if (modes[i].mode == ContactMode::Sliding) f.tangential = f.friction * f.normal;
      continue;
    }
    apply_friction_bound(f, modes[i], f.friction, moment_friction[i]);
    f.force = Vector3(f.tangential, 0.0, f.normal);
    f.torque = Vector3(0.0, f.moment, 0.0);
    if (contacts[i].kind != ContactKind::Sole) continue;
    const HeelToeForces split = heel_toe_split(f.normal, f.moment, contacts[i].heel, contacts[i].toe);
    f.heel = split.heel;
    f.toe = split.toe;
  }
}

std::vector<ContactForce> contact_forces(const ContactSet& contacts, const ContactModes& modes,
                                         const ConstraintRows& rows, const VectorX& multipliers) {
  std::vector<ContactForce> forces(contacts.size());
  std::vector<double> moment_friction(contacts.size(), 0.0);
  fill_contact_forces(contacts, modes, rows.size(), rows.contact.data(), rows.kind.data(), rows.friction.data(),
                      rows.force.data(), rows.torque.data(), multipliers.data(), forces, moment_friction);
  return forces;
}

Vector3 point_acceleration(const Data& data, int body, const Vector3& point) {
  // Spatial quantities in world coordinates at the world origin; classical acceleration at p:
  // a_O + α × p + ω × (v_O + ω × p).
  const Transform& x = data.body_placement[body];
  const Vector6 v = x.act_motion(data.body_velocity[body]);
  const Vector6 a = x.act_motion(data.body_acceleration[body]);
  const Vector3 p = x.act_point(point);
  const Vector3 w = v.head<3>();
  return a.tail<3>() + a.head<3>().cross(p) + w.cross(Vector3(v.tail<3>() + w.cross(p)));
}

std::vector<CandidateGroup> candidate_groups(const ContactSet& contacts, std::vector<char> candidate, bool sticking,
                                             bool sliding, const std::vector<ContactState>& sticking_states) {
  // Close the mask under sole ↔ (heel, toe) and sole ↔ corners and edges (three corners at the ground, counting the
// ends of candidate edges, make a spatial sole flat).
  for (int i = 0; i < contacts.size(); ++i) {
    const Contact& c = contacts[i];
    if (c.kind != ContactKind::Sole) continue;
    if (c.spatial()) {
      // The corners at the ground, as corners or as the ends of edges: three make the sole flat.
      std::vector<char> down(contacts.size(), 0);
      for (int k : c.corner_contacts) down[k] = candidate[k];
      for (int e : c.edge_contacts)
        if (candidate[e]) down[contacts[e].corner_contacts[0]] = down[contacts[e].corner_contacts[1]] = 1;
      int corners = 0;
      for (int k : c.corner_contacts) corners += down[k];
      if (corners >= 3) candidate[i] = 1;
      // Both ends of an edge at the ground: the foot may rest on that edge.
      for (int e : c.edge_contacts)
        if (down[contacts[e].corner_contacts[0]] && down[contacts[e].corner_contacts[1]]) candidate[e] = 1;
      if (candidate[i]) {
        for (int k : c.corner_contacts) candidate[k] = 1;
        for (int k : c.edge_contacts) candidate[k] = 1;
      }
      continue;
    }
    if (candidate[c.heel_contact] && candidate[c.toe_contact]) candidate[i] = 1;
    if (candidate[i]) candidate[c.heel_contact] = candidate[c.toe_contact] = 1;
  }
  auto states = [&](int i) {
    std::vector<ContactState> out;
    if (sticking) out.push_back(sticking_states[i]);
    if (sliding && contacts[i].spatial()) {
      out.push_back(ContactState::sliding_along(Vector3::Zero()));
    } else if (sliding) {
      out.push_back(ContactState::sliding(+1));
      out.push_back(ContactState::sliding(-1));
    }
    return out;
  };
  std::vector<CandidateGroup> groups;
  std::vector<char> grouped(contacts.size(), 0);
  for (int i = 0; i < contacts.size(); ++i) {
    if (!candidate[i] || grouped[i]) continue;
    const Contact& c = contacts[i];
    CandidateGroup g;
    if (c.kind == ContactKind::Sole && c.spatial()) {
      g.members = {i};
      g.members.insert(g.members.end(), c.corner_contacts.begin(), c.corner_contacts.end());
      g.members.insert(g.members.end(), c.edge_contacts.begin(), c.edge_contacts.end());
    } else if (c.kind == ContactKind::Sole) {
      g.members = {i, c.heel_contact, c.toe_contact};
    } else if (c.sole >= 0 && candidate[c.sole]) {
      continue;   // grouped with its sole
    } else if (c.sole >= 0 && contacts[c.sole].spatial()) {
      // A corner or edge of a spatial sole that is not a candidate itself: the sole's candidate corners and edges
      // are one group all the same (one of them active at most).
      const Contact& sole = contacts[c.sole];
      for (const std::vector<int>* part : {&sole.corner_contacts, &sole.edge_contacts})
        for (int k : *part)
          if (candidate[k]) g.members.push_back(k);
    } else {
      g.members = {i};
    }
    g.options.push_back(ModeOption());
    for (int member : g.members) {
      grouped[member] = 1;
      for (const ContactState& st : states(member)) g.options.push_back(ModeOption{{{member, st}}});
    }
    groups.push_back(std::move(g));
  }
  return groups;
}

std::vector<ContactState> sticking_states(const ContactSet& contacts, const Data& data, const Ground& ground,
                                          const ContactModes& keep) {
  std::vector<ContactState> out(contacts.size());
  for (int i = 0; i < contacts.size(); ++i) {
    const Contact& c = contacts[i];
    const Transform& body = data.body_placement[c.body];
    const Vector3 p = body.act_point(c.placement.translation);
    if (keep[i].mode == ContactMode::Sticking) {
      out[i] = c.spatial() ? keep[i] : ContactState::sticking(keep[i].anchor_x);
    } else if (c.spatial()) {
      out[i] = ContactState::sticking_at(p, yaw_in_plane(body.rotation * c.placement.rotation, ground.plane_under(p)));
    } else {
      out[i] = ContactState::sticking(p.x());
    }
  }
  return out;
}

std::vector<Matrix3> tangent_bases(const ContactSet& contacts, const Data& data, const Ground& ground) {
  std::vector<Matrix3> out(contacts.size());
  for (int i = 0; i < contacts.size(); ++i)
    out[i] = ground.plane_under(data.body_placement[contacts[i].body].act_point(contacts[i].placement.translation)).basis;
  return out;
}

}  // namespace heeltoe::detail
