// The replay of a run (view_replay.hpp): the CSV's columns read by name, the robot's placements by heeltoe's own
// forward kinematics at every row.
#include "view_replay.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "heeltoe/algorithms/center_of_mass.hpp"
#include "heeltoe/algorithms/kinematics.hpp"
#include "heeltoe/contact/contact_set.hpp"
#include "heeltoe/contact/ground.hpp"
#include "heeltoe/core/error.hpp"
#include "heeltoe/io/text_file.hpp"
#include "heeltoe/io/urdf.hpp"
#include "heeltoe/io/urdf_visuals.hpp"
#include "heeltoe/model/data.hpp"
#include "heeltoe/scenarios/scenario_contacts.hpp"

namespace heeltoe::cli {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A contact slides when its point moves along the ground faster than this (m/s), or when its friction force is at
// K f_n (a sticking contact's multiplier is below it, a sliding one's is −s K f_n exactly).
constexpr double kSlipSpeed = 1e-6;
constexpr double kFrictionTolerance = 1e-9;
// The run's centre of mass columns must be the scenario robot's to this (m).
constexpr double kComTolerance = 1e-6;

std::string number_text(double x) {
  char digits[32];
  const auto r = std::to_chars(digits, digits + sizeof digits, x);
  return std::string(digits, r.ptr);
}

// The shipped scenario's robot, or another: the q columns tell which base the run had.
ViewBase detect_base(const CsvTable& state) {
  if (state.has("q.base_x") || state.has("q.base_z") || state.has("q.base_pitch")) return ViewBase::Planar;
  if (state.has("q.root_joint.x") || state.has("q.root_joint.qw")) return ViewBase::Floating;
  throw Error(state.source() + ": no column of the robot's base: a planar run has q.base_x, q.base_z and "
              "q.base_pitch, a 3-D run q.root_joint.x, .y, .z, .qx, .qy, .qz, .qw (docs/cli.md); is this a state "
              "file of heeltoe walk?");
}

// The robot's size: the largest distance between two of its frames at the neutral configuration, with its soles.
double robot_scale(const Model& model, Data& data, const ContactSet& contacts) {
  const VectorX q = model.neutral_configuration();
  forward_kinematics(model, data, q);
  update_frame_placements(model, data);
  std::vector<Vector3> points;
  for (int f = 0; f < model.nframes(); ++f) points.push_back(data.frame_placement[f].translation);
  for (int c = 0; c < contacts.size(); ++c) {
    const Contact& k = contacts[c];
    if (k.kind != ContactKind::Sole) continue;
    points.push_back(data.body_placement[k.body].act_point(k.heel_point()));
    points.push_back(data.body_placement[k.body].act_point(k.toe_point()));
  }
  double largest = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j) largest = std::max(largest, (points[i] - points[j]).norm());
  return largest > 1e-6 ? largest : 1.0;
}

// The pieces drawn for each link: its URDF visuals where it has boxes, cylinders or spheres, else capsules from its
// joint to its children's joints and to its named frames (or a ball at its centre of mass), and a plate per sole.
void add_shapes(Replay& r, const Model& model, const ContactSet& contacts, const UrdfDrawing& drawing,
                const std::vector<int>& drawn_index) {
  const double radius = 0.015 * r.scale;
  std::vector<bool> has_visual(static_cast<std::size_t>(model.nbodies()), false);
  for (const UrdfVisual& v : drawing.visuals) {
    if (v.shape == UrdfVisual::Shape::Mesh || !model.has_frame(v.link)) continue;
    const Frame& f = model.frame(model.frame_index(v.link));
    const int drawn = drawn_index[static_cast<std::size_t>(f.body)];
    if (drawn < 0) continue;
    const Transform placed = f.placement * v.origin;
    ViewShape s;
    s.body = drawn;
    s.position = placed.translation;
    s.rotation = Quaternion(placed.rotation).normalized();
    switch (v.shape) {
      case UrdfVisual::Shape::Box: s.kind = "box", s.size = v.size; break;
      case UrdfVisual::Shape::Cylinder: s.kind = "cylinder", s.radius = v.radius, s.length = v.length; break;
      case UrdfVisual::Shape::Sphere: s.kind = "sphere", s.radius = v.radius; break;
      case UrdfVisual::Shape::Mesh: break;
    }
    s.has_color = v.has_color;
    if (v.has_color) std::copy(v.rgba, v.rgba + 4, s.rgba);
    r.shapes.push_back(s);
    has_visual[static_cast<std::size_t>(f.body)] = true;
  }
  for (int b = 1; b < model.nbodies(); ++b) {
    const int drawn = drawn_index[static_cast<std::size_t>(b)];
    if (drawn < 0 || has_visual[static_cast<std::size_t>(b)]) continue;
    // A last link of a chain whose mass is spread in all three directions (a box, a torso): the uniform box of its
    // inertia (edges √(6 (I_j + I_k − I_i) / m) along its principal axes), at its centre of mass.
    const Inertia& inertia = model.body_inertia(b);
    if (model.children(b).empty() && inertia.mass > 0.0) {
      const Eigen::SelfAdjointEigenSolver<Matrix3> principal(inertia.rotational);
      const Vector3 I = principal.eigenvalues();
      Vector3 edges;
      for (int i = 0; i < 3; ++i)
        edges[i] = std::sqrt(std::max(0.0, 6.0 * (I[(i + 1) % 3] + I[(i + 2) % 3] - I[i]) / inertia.mass));
      if (edges.minCoeff() > 0.05 * edges.maxCoeff()) {
        Matrix3 axes = principal.eigenvectors();
        if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
        ViewShape s;
        s.kind = "box";
        s.body = drawn;
        s.position = inertia.com;
        s.rotation = Quaternion(axes).normalized();
        s.size = edges;
        r.shapes.push_back(s);
        continue;
      }
    }
    std::vector<Vector3> ends;
    for (int child : model.children(b)) ends.push_back(model.joint_placement(child).translation);
    for (int f = 0; f < model.nframes(); ++f) {
      const Frame& frame = model.frame(f);
      if (frame.body == b && (frame.kind == FrameKind::Fixed || frame.kind == FrameKind::Point))
        ends.push_back(frame.placement.translation);
    }
    bool any = false;
    for (const Vector3& e : ends) {
      if (e.norm() < 1e-9) continue;
      bool repeated = false;
      for (const ViewShape& s : r.shapes)
        repeated = repeated || (s.kind == "capsule" && s.body == drawn && (s.b - e).norm() < 1e-9);
      if (repeated) continue;
      ViewShape s;
      s.kind = "capsule";
      s.body = drawn;
      s.b = e;
      s.radius = radius;
      r.shapes.push_back(s);
      any = true;
    }
    if (!any) {
      ViewShape s;
      s.kind = "sphere";
      s.body = drawn;
      s.position = model.body_inertia(b).com;
      s.radius = 2.0 * radius;
      r.shapes.push_back(s);
    }
  }
  for (int c = 0; c < contacts.size(); ++c) {
    const Contact& k = contacts[c];
    if (k.kind != ContactKind::Sole) continue;
    ViewShape s;
    s.kind = "plate";
    s.name = k.name;
    s.body = drawn_index[static_cast<std::size_t>(k.body)];
    s.position = k.placement.translation;
    s.rotation = Quaternion(k.placement.rotation).normalized();
    s.heel = k.heel;
    s.toe = k.toe;
    s.size = Vector3(k.toe - k.heel, 0.3 * (k.toe - k.heel), std::min(0.04 * r.scale, 0.2 * (k.toe - k.heel)));
    r.shapes.push_back(s);
  }
}

// The events file: t, from, to, condition (heel_x and any other column are not drawn).
void read_events(Replay& r, const CsvTable& events) {
  const std::string why = "a column of heeltoe walk's event file (docs/cli.md)";
  const std::vector<double> t = events.numbers("t", why);
  const std::vector<std::string> from = events.texts("from", why), to = events.texts("to", why),
                                 condition = events.texts("condition", why);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i > 0 && t[i] < t[i - 1])
      throw Error(events.source() + ", line " + std::to_string(events.line(i)) + ": t = " + number_text(t[i]) +
                  " is before the previous event's " + number_text(t[i - 1]) + " (events are in time order)");
    r.events.push_back({t[i], from[i], to[i], condition[i]});
  }
}

// Phases as bands: from the events (each event's `to` until the next event), else from the state's phase column.
void make_phases(Replay& r) {
  const double t0 = r.time.front(), t1 = r.time.back();
  auto add = [&](double begin, double end, const std::string& name) {
    begin = std::max(begin, t0);
    end = std::min(end, t1);
    if (!(end > begin) || name.empty()) return;
    if (!r.phases.empty() && r.phases.back().name == name && r.phases.back().end == begin) {
      r.phases.back().end = end;
      return;
    }
    r.phases.push_back({begin, end, name});
  };
  if (!r.events.empty()) {
    if (r.events.front().time > t0 && !r.phase.empty()) add(t0, r.events.front().time, r.phase.front());
    for (std::size_t i = 0; i < r.events.size(); ++i) {
      const double end = i + 1 < r.events.size() ? r.events[i + 1].time : t1;
      add(r.events[i].time, end, r.events[i].to);
    }
    return;
  }
  if (r.phase.empty() || r.phase.front().empty()) return;
  std::size_t start = 0;
  for (std::size_t i = 1; i <= r.frames; ++i)
    if (i == r.frames || r.phase[i] != r.phase[start]) {
      add(r.time[start], i == r.frames ? t1 : r.time[i], r.phase[start]);
      start = i;
    }
}

}  // namespace

Replay make_replay(const WalkScenario& scenario, const std::string& scenario_path, const CsvTable& state,
                   const CsvTable* events, ViewBase base) {
  Replay r;
  r.title = scenario.name;
  r.description = scenario.description;
  r.scenario_path = scenario_path;
  r.state_path = state.source();
  if (events) r.events_path = events->source();
  r.slope = scenario.slope;
  r.ground = scenario.ground;
  if (state.rows() == 0) throw Error(state.source() + ": the file has a header but no rows: nothing to replay");

  // The scenario's floating base, else the base the columns show (a planar scenario's rows may be 3-D ones).
  if (base == ViewBase::Auto) base = scenario.base == Base::Floating ? ViewBase::Floating : detect_base(state);
  r.base = base == ViewBase::Planar ? "planar" : "floating";
  std::string urdf_text, why;
  if (!read_text_file(scenario.urdf, kUrdfFileLimit, "a URDF file", urdf_text, why))
    throw ModelError("URDF '" + scenario.urdf + "': " + why);
  const Model model = load_urdf_string(urdf_text, base == ViewBase::Planar ? Base::Planar : Base::Floating,
                                       scenario.urdf);
  const UrdfDrawing drawing = read_urdf_drawing(urdf_text, scenario.urdf);
  Data data(model);
  const ContactSet contacts = scenario_contacts(scenario, model);
  const Ground ground(scenario.ground);
  r.scale = robot_scale(model, data, contacts);
  r.weight = model.total_mass() * scenario.gravity;

  // Drawn bodies: the moving bodies that are links of the URDF (not the planar base's massless carriers).
  std::vector<int> drawn_index(static_cast<std::size_t>(model.nbodies()), -1), drawn_body;
  for (int b = 1; b < model.nbodies(); ++b)
    if (std::find(drawing.links.begin(), drawing.links.end(), model.body_name(b)) != drawing.links.end()) {
      drawn_index[static_cast<std::size_t>(b)] = static_cast<int>(drawn_body.size());
      drawn_body.push_back(b);
      r.bodies.push_back(model.body_name(b));
    }
  add_shapes(r, model, contacts, drawing, drawn_index);

  // Contacts and feet.
  std::vector<int> foot_of(static_cast<std::size_t>(contacts.size()), -1);
  for (int c = 0; c < contacts.size(); ++c) {
    const Contact& k = contacts[c];
    if (k.kind == ContactKind::Sole) {
      foot_of[static_cast<std::size_t>(c)] = static_cast<int>(r.feet.size());
      r.feet.push_back(k.name);
    } else if (k.sole >= 0) {
      foot_of[static_cast<std::size_t>(c)] = foot_of[static_cast<std::size_t>(k.sole)];
    }
    r.contacts.push_back({k.name, k.kind == ContactKind::Sole ? "sole" : "point", foot_of[static_cast<std::size_t>(c)]});
  }

  // Columns, by name: every q is needed; v, the forces' tangential parts and the sole splits are read when there.
  const std::string of_run = " of the run of scenario '" + scenario.name + "' (" + scenario_path + ")";
  r.time = state.numbers("t", "the time of each row");
  r.frames = state.rows();
  for (std::size_t i = 1; i < r.frames; ++i)
    if (r.time[i] < r.time[i - 1])
      throw Error(state.source() + ", line " + std::to_string(state.line(i)) + ": t = " + number_text(r.time[i]) +
                  " is before the previous row's " + number_text(r.time[i - 1]) + " (rows are in time order)");
  const std::vector<std::string> q_names = model.q_names(), v_names = model.v_names();
  std::vector<std::vector<double>> q_col, v_col;
  for (const std::string& n : q_names)
    q_col.push_back(state.numbers("q." + n, "a coordinate of the robot '" + model.name() + "'" + of_run));
  bool have_v = true;
  for (const std::string& n : v_names) have_v = have_v && state.has("v." + n);
  if (have_v)
    for (const std::string& n : v_names) v_col.push_back(state.numbers("v." + n, "a velocity"));
  // A contact's columns: planar n, t (and a sole's heel, toe); 3-D n, fx, fy, fz (and a sole's or edge's cop_x,
  // cop_y).
  struct ForceColumns {
    std::vector<double> n, t, fx, fy, fz, heel, toe, cop_x, cop_y;
  };
  std::vector<ForceColumns> force(static_cast<std::size_t>(contacts.size()));
  for (int c = 0; c < contacts.size(); ++c) {
    const std::string p = "f." + contacts[c].name + ".";
    ForceColumns& f = force[static_cast<std::size_t>(c)];
    f.n = state.numbers(p + "n", "the normal force on the contact '" + contacts[c].name + "'" + of_run);
    if (state.has(p + "fx") || state.has(p + "fy") || state.has(p + "fz")) {
      const std::string whose = " on the contact '" + contacts[c].name + "'";
      f.fx = state.numbers(p + "fx", "the force along world x" + whose);
      f.fy = state.numbers(p + "fy", "the force along world y" + whose);
      f.fz = state.numbers(p + "fz", "the force along world z" + whose);
      if (state.has(p + "cop_x") || state.has(p + "cop_y")) {
        f.cop_x = state.numbers(p + "cop_x", "the centre of pressure along the sole frame's x" + whose);
        f.cop_y = state.numbers(p + "cop_y", "the centre of pressure along the sole frame's y" + whose);
      }
    } else {
      f.t = state.numbers(p + "t", "the tangential force on the contact '" + contacts[c].name + "'" + of_run);
    }
    if (contacts[c].kind == ContactKind::Sole && (state.has(p + "heel") || state.has(p + "toe"))) {
      f.heel = state.numbers(p + "heel", "the heel part of the sole's normal force");
      f.toe = state.numbers(p + "toe", "the toe part of the sole's normal force");
    }
  }
  std::vector<std::vector<double>> com_col;
  for (const char* axis : {"x", "y", "z"})
    if (state.has(std::string("com.") + axis))
      com_col.push_back(state.numbers(std::string("com.") + axis, "the centre of mass"));
    else
      com_col.emplace_back();
  if (state.has("phase")) r.phase = state.texts("phase", "");
  // Every other numeric column for the plot pane (and checked as numbers).
  for (const std::string& name : state.header()) {
    if (name == "t" || name == "phase" || name == "stance") continue;
    const std::vector<double> values = state.numbers(name, "");
    r.plot_columns.push_back(name);
    for (double x : values) r.plot_values.push_back(static_cast<float>(x));
  }

  // Row by row.
  const std::size_t nb = drawn_body.size(), nc = static_cast<std::size_t>(contacts.size()), nf = r.feet.size();
  r.body_position.resize(r.frames * nb * 3);
  r.body_rotation.resize(r.frames * nb * 4);
  r.com.resize(r.frames * 3);
  r.contact_point.resize(r.frames * nc * 3);
  r.contact_force.resize(r.frames * nc * 3);
  r.contact_mode.resize(r.frames * nc);
  r.cop.assign(r.frames * nf * 3, kNaN);
  VectorX q(model.nq()), v = VectorX::Zero(model.nv());
  std::vector<int> body_frame(static_cast<std::size_t>(model.nbodies()), -1);
  for (int b = 1; b < model.nbodies(); ++b) body_frame[static_cast<std::size_t>(b)] = model.frame_index(model.body_name(b));
  const int q_quat = base == ViewBase::Floating ? model.q_index(model.joint_name(1)) + 3 : -1;
  for (std::size_t i = 0; i < r.frames; ++i) {
    const std::string at = state.source() + ", line " + std::to_string(state.line(i));
    for (std::size_t k = 0; k < q_col.size(); ++k) q[static_cast<Eigen::Index>(k)] = q_col[k][i];
    if (q_quat >= 0) {
      const double norm = q.segment<4>(q_quat).norm();
      if (std::abs(norm - 1.0) > 1e-6)
        throw Error(at + ": the base quaternion (q.root_joint.qx … qw) has norm " + number_text(norm) +
                    ", not 1");
      q.segment<4>(q_quat) /= norm;
    }
    for (std::size_t k = 0; k < v_col.size(); ++k) v[static_cast<Eigen::Index>(k)] = v_col[k][i];
    forward_kinematics(model, data, q, v);
    update_frame_placements(model, data);
    for (std::size_t k = 0; k < nb; ++k) {
      const Transform& X = data.body_placement[static_cast<std::size_t>(drawn_body[k])];
      const Quaternion rot(X.rotation);
      for (int j = 0; j < 3; ++j) r.body_position[(i * nb + k) * 3 + static_cast<std::size_t>(j)] = X.translation[j];
      const double xyzw[4] = {rot.x(), rot.y(), rot.z(), rot.w()};
      for (int j = 0; j < 4; ++j) r.body_rotation[(i * nb + k) * 4 + static_cast<std::size_t>(j)] = static_cast<float>(xyzw[j]);
    }
    const Vector3 com = center_of_mass(model, data, q);
    for (int j = 0; j < 3; ++j) {
      r.com[i * 3 + static_cast<std::size_t>(j)] = com[j];
      const std::vector<double>& column = com_col[static_cast<std::size_t>(j)];
      if (!column.empty() && std::abs(column[i] - com[j]) > kComTolerance * std::max(1.0, r.scale))
        throw Error(at + ": com." + "xyz"[j] + " = " + number_text(column[i]) + " m, but the robot of " +
                    scenario.urdf + " has its centre of mass at " + number_text(com[j]) + " m in this state: the " +
                    "file is not a run of scenario '" + scenario.name + "' (pass the scenario that wrote it: "
                    "--scenario FILE)");
    }
    // Contacts: the point of application (a sole's centre of pressure), the world force, the mode.
    std::vector<double> foot_load(nf, 0.0);
    std::vector<Vector3> foot_moment(nf, Vector3::Zero());
    std::vector<bool> foot_active(nf, false);
    for (std::size_t c = 0; c < nc; ++c) {
      const Contact& k = contacts[static_cast<int>(c)];
      const ForceColumns& f = force[c];
      const Transform& X = data.body_placement[static_cast<std::size_t>(k.body)];
      Vector3 point;
      const double fn = f.n[i];
      if (!f.cop_x.empty()) {
        // A 3-D sole or edge: its centre of pressure in its frame's x–y plane.
        point = X.act_point(k.placement.act_point(Vector3(f.cop_x[i], f.cop_y[i], 0.0)));
      } else if (k.kind == ContactKind::Sole) {
        double along = 0.0;
        if (!f.heel.empty() && f.heel[i] + f.toe[i] > 0.0)
          along = (f.heel[i] * k.heel + f.toe[i] * k.toe) / (f.heel[i] + f.toe[i]);
        point = X.act_point(k.placement.act_point(Vector3(along, 0.0, 0.0)));
      } else {
        point = X.act_point(k.placement.translation);
      }
      // The whole force (3-D), or the planar one; its part along the ground's tangent plane under the point.
      const Vector3 world_force = f.t.empty() ? Vector3(f.fx[i], f.fy[i], f.fz[i]) : Vector3(f.t[i], 0.0, fn);
      const Vector3 normal = ground.plane_under(point).normal();
      const Vector3 tangential = world_force - world_force.dot(normal) * normal;
      std::uint8_t mode = kModeOff;
      if (fn > 0.0) {
        // Friction bound under the contact: a sole's is the heel and toe grounds' mix (K_h F_R + K_t F_F) / f_n.
        double K = ground.friction(point.x());
        if (k.kind == ContactKind::Sole && !f.heel.empty() && f.heel[i] + f.toe[i] > 0.0) {
          const double xh = X.act_point(k.heel_point()).x(), xt = X.act_point(k.toe_point()).x();
          K = (ground.friction(xh) * f.heel[i] + ground.friction(xt) * f.toe[i]) / (f.heel[i] + f.toe[i]);
        }
        double speed = 0.0;
        if (have_v) {
          const int bf = body_frame[static_cast<std::size_t>(k.body)];
          const Vector6 twist = frame_velocity(model, data, bf);
          const Vector3 pv = twist.tail<3>() + twist.head<3>().cross(point - X.translation);
          speed = (pv - pv.dot(normal) * normal).norm();
        }
        const bool at_bound = tangential.norm() >= K * fn * (1.0 - kFrictionTolerance);
        mode = at_bound || speed > kSlipSpeed ? kModeSliding : kModeSticking;
        const int foot = foot_of[c];
        if (foot >= 0) {
          foot_active[static_cast<std::size_t>(foot)] = true;
          foot_load[static_cast<std::size_t>(foot)] += fn;
          foot_moment[static_cast<std::size_t>(foot)] += fn * point;
        }
      } else {
        // Released: carrying nothing, yet touching the ground (within 1e-3 of the robot's size).
        const double gap = ground.distance(point);
        if (gap < 1e-3 * r.scale) mode = kModeReleased;
      }
      for (int j = 0; j < 3; ++j) {
        r.contact_point[(i * nc + c) * 3 + static_cast<std::size_t>(j)] = point[j];
        r.contact_force[(i * nc + c) * 3 + static_cast<std::size_t>(j)] = static_cast<float>(world_force[j]);
      }
      r.contact_mode[i * nc + c] = mode;
    }
    // A sole's heel and toe are released with it: only an active sole or point says anything about the foot.
    for (std::size_t c = 0; c < nc; ++c) {
      const int foot = foot_of[c];
      if (foot >= 0 && foot_active[static_cast<std::size_t>(foot)] && r.contact_mode[i * nc + c] == kModeReleased)
        r.contact_mode[i * nc + c] = kModeOff;
    }
    for (std::size_t foot = 0; foot < nf; ++foot)
      if (foot_load[foot] > 0.0) {
        const Vector3 cop = foot_moment[foot] / foot_load[foot];
        for (int j = 0; j < 3; ++j) r.cop[(i * nf + foot) * 3 + static_cast<std::size_t>(j)] = cop[j];
      }
  }
  if (events) read_events(r, *events);
  make_phases(r);
  return r;
}

}  // namespace heeltoe::cli
