// The visual geometry of a URDF's links (<visual>: boxes, cylinders, spheres, meshes by file name), for drawing a
// robot (heeltoe view). Dynamics never read it: load_urdf ignores <visual>. A <capsule> is not read: urdfdom 3.0
// (Debian 12) does not know the element and reports an error, so load_urdf refuses such a file before this is asked.
#pragma once

#include <string>
#include <vector>

#include "heeltoe/spatial/transform.hpp"

namespace heeltoe {

struct UrdfVisual {
  enum class Shape { Box, Cylinder, Sphere, Mesh };
  std::string link;                // the link it belongs to (a model frame: every link is one, fixed links too)
  Shape shape = Shape::Box;
  Transform origin;                // the geometry's frame in the link's frame (<origin>)
  Vector3 size = Vector3::Zero();  // Box: edge lengths along x, y, z (m)
  double radius = 0.0;             // Cylinder (axis z), Sphere (m)
  double length = 0.0;             // Cylinder (m)
  std::string mesh;                // Mesh: the file name as written (heeltoe draws no meshes)
  bool has_color = false;
  double rgba[4] = {0.0, 0.0, 0.0, 1.0};   // <material><color>, when given (also through a named material)
};

struct UrdfDrawing {
  std::vector<std::string> links;   // every link of the file, in name order
  std::vector<UrdfVisual> visuals;  // every link's visuals, links in name order, each link's in document order
};

// The text must be a URDF that load_urdf_string accepts (the caller loads the model first, which checks it); throws
// ModelError naming `source` otherwise.
UrdfDrawing read_urdf_drawing(const std::string& xml, const std::string& source);

}  // namespace heeltoe
