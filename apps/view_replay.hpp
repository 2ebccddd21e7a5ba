// `heeltoe view`'s data: a run's state CSV (and its event CSV) turned, with heeltoe's own kinematics of the
// scenario's robot, into what the page draws at every row — the world placement of every link, the contact points
// with their forces and modes, the centre of mass, the centre of pressure under each sole — so that the page is a
// player and never a second kinematics engine (docs/viewer.md). Planar and 3-D runs give the same kind of data.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "heeltoe/io/csv_table.hpp"
#include "heeltoe/scenarios/walk_scenario.hpp"

namespace heeltoe::cli {

// The robot's base, as the run's q columns say: planar (q.base_x, q.base_z, q.base_pitch) or floating (q.root_joint.x
// y z, q.root_joint.qx qy qz qw).
enum class ViewBase { Auto, Planar, Floating };

// One drawn piece of a link, in the link's body coordinates.
struct ViewShape {
  std::string kind;                    // "capsule" (a → b, radius), "box" (size), "cylinder" (radius, length, axis
                                       // z), "sphere" (radius), "plate" (a sole: heel → toe along x, width, thickness
                                       // below the sole frame)
  int body = 0;                        // index into Replay::bodies
  Vector3 a = Vector3::Zero(), b = Vector3::Zero();   // capsule ends
  Vector3 position = Vector3::Zero();  // box, cylinder, sphere, plate: the shape's frame in the body
  Quaternion rotation = Quaternion::Identity();
  Vector3 size = Vector3::Zero();      // box: edges; plate: (toe − heel, width, thickness)
  double radius = 0.0, length = 0.0;
  double heel = 0.0, toe = 0.0;        // plate: along its frame's x
  std::string name;                    // plate: the sole's contact name
  bool has_color = false;
  double rgba[4] = {0.6, 0.65, 0.72, 1.0};
};

struct ViewContact {
  std::string name;
  std::string kind;   // "sole" or "point"
  int foot = -1;      // index into Replay::feet for a sole and its heel and toe points, −1 for a lone point
};

// Contact modes as the page colours them.
enum ViewMode : std::uint8_t { kModeOff = 0, kModeSticking = 1, kModeSliding = 2, kModeReleased = 3 };

struct ViewEvent {
  double time = 0.0;
  std::string from, to, condition;
};

struct ViewPhase {
  double begin = 0.0, end = 0.0;
  std::string name;
};

struct Replay {
  std::string title, description, scenario_path, state_path, events_path;
  std::string base;                          // "planar" or "floating"
  double scale = 1.0;                        // the robot's size (m): the largest distance between its frames
  double slope = 0.0;                        // the scenario's slope (rad): the page tilts the ground by it
  double weight = 0.0;                       // m g of the robot (N): the force arrows' scale
  std::vector<GroundRegion> ground;          // regions, as the scenario gives them
  std::vector<std::string> bodies;           // drawn links (one per moving body that is a URDF link)
  std::vector<ViewShape> shapes;
  std::vector<ViewContact> contacts;         // in the scenario's (and the CSV's) order
  std::vector<std::string> feet;             // soles, by contact name

  std::size_t frames = 0;                    // one per CSV row
  std::vector<double> time;                  // (frames)
  std::vector<double> body_position;         // (frames × bodies × 3), world
  std::vector<float> body_rotation;          // (frames × bodies × 4), world, quaternion x y z w
  std::vector<double> com;                   // (frames × 3)
  std::vector<double> contact_point;         // (frames × contacts × 3): where the force acts
  std::vector<float> contact_force;          // (frames × contacts × 3), world (N)
  std::vector<std::uint8_t> contact_mode;    // (frames × contacts), ViewMode
  std::vector<double> cop;                   // (frames × feet × 3), NaN where the foot carries nothing
  std::vector<std::string> phase;            // (frames), the phase column ("" if the CSV has none)

  std::vector<ViewEvent> events;
  std::vector<ViewPhase> phases;
  std::vector<std::string> plot_columns;     // every numeric column of the state CSV but t
  std::vector<float> plot_values;            // (plot_columns × frames), column after column
};

// Builds the replay of `state` (its file `state_path`) for `scenario`; `events` may be null. Throws Error with a
// sentence naming the file, line and column for anything the page could not show truthfully: a missing or
// malformed column, a time that goes back, a base quaternion that is not a unit one, a centre of mass that is not
// the scenario robot's.
Replay make_replay(const WalkScenario& scenario, const std::string& scenario_path, const CsvTable& state,
                   const CsvTable* events, ViewBase base);

// The page's data as JSON (arrays as base64 of little-endian float64, float32 or uint8).
std::string replay_json(const Replay& replay);

// The whole self-contained page: the viewer's HTML, CSS and script (three.js bundled) with the data. Error when this
// heeltoe was built without the viewer's script (docs/viewer.md, "Building").
std::string replay_page(const Replay& replay);
bool viewer_built();

}  // namespace heeltoe::cli
