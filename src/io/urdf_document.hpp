// A URDF text parsed by urdfdom, for the model loader (urdf.cpp) and the visual geometry reader (urdf_visuals.cpp):
// one place where urdfdom is called, its messages captured and its document freed.
#pragma once

#include <urdf_parser/urdf_parser.h>

#include <string>

#include "heeltoe/spatial/transform.hpp"

namespace heeltoe::detail {

// The parse of one URDF text. urdfdom reports through console_bridge's process-wide handler: the parse holds a lock
// and captures the messages, so that parses in several threads neither mix their messages nor print them. urdfdom's
// links own their children through shared pointers: joints that close a loop make a cycle of owners, so the links'
// child lists are cut when the document goes.
class UrdfDocument {
 public:
  // Throws ModelError naming `source` when the text is not an XML document urdfdom can be given (xml_check.hpp).
  UrdfDocument(const std::string& xml, const std::string& source);
  ~UrdfDocument();
  UrdfDocument(const UrdfDocument&) = delete;
  UrdfDocument& operator=(const UrdfDocument&) = delete;

  urdf::ModelInterfaceSharedPtr model;   // null when urdfdom failed
  std::string log;                       // urdfdom's warnings and errors, "; "-separated
  std::string errors;                    // its errors only
};

// A URDF pose as a transform (its quaternion normalised).
Transform to_transform(const urdf::Pose& pose);

}  // namespace heeltoe::detail
