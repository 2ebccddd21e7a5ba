// One URDF parse by urdfdom with its messages captured (urdf_document.hpp).
#include "urdf_document.hpp"

#include <console_bridge/console.h>

#include <mutex>

#include "heeltoe/core/error.hpp"
#include "xml_check.hpp"

namespace heeltoe::detail {

namespace {

// Collects urdfdom's messages (sent through console_bridge) so that they end up in our exception.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!messages.empty()) messages += "; ";
      messages += text;
    }
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      if (!errors.empty()) errors += "; ";
      errors += text;
    }
  }
  std::string messages;  // warnings and errors
  std::string errors;    // errors only
};

std::mutex& log_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

UrdfDocument::UrdfDocument(const std::string& xml, const std::string& source) {
  // Texts urdfdom would call "Error document empty." or parse by deep recursion.
  const std::string problem = xml_problem(xml);
  if (!problem.empty()) throw ModelError("URDF '" + source + "': " + problem);
  // The process-wide handler swapped for ours for the duration of the parse, under the lock.
  std::lock_guard<std::mutex> lock(log_mutex());
  CapturedLog capture;
  console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&capture);
  try {
    model = urdf::parseURDF(xml);
  } catch (...) {
    console_bridge::useOutputHandler(previous);
    throw;
  }
  console_bridge::useOutputHandler(previous);
  log = capture.messages;
  errors = capture.errors;
}

UrdfDocument::~UrdfDocument() {
  // Cut the cycles of shared owners that loop-closing joints make.
  if (!model) return;
  for (auto& entry : model->links_) {
    entry.second->child_links.clear();
    entry.second->child_joints.clear();
  }
}

Transform to_transform(const urdf::Pose& pose) {
  const Quaternion quat(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  return Transform(quat.normalized().toRotationMatrix(), Vector3(pose.position.x, pose.position.y, pose.position.z));
}

}  // namespace heeltoe::detail
