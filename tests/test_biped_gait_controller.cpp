// The biped's gait controller keeps its promise to the contact simulator (Controller::leaves_kinematics): after every
// torque call, with the puppet input alone and with feedback, the workspace holds the placements and joint
// transforms of a forward kinematics at the q it was given, bit for bit (the simulator's KKT solve takes them from
// there).
#include <catch2/catch.hpp>

#include <random>

#include "contact_test_models.hpp"
#include "heeltoe/control/biped_gait_controller.hpp"
#include "test_models.hpp"

using namespace heeltoe;

TEST_CASE("the biped gait controller leaves the forward kinematics of its q in the workspace", "[control]") {
  const Model model = test::maeba_biped();
  const ContactSet contacts = test::maeba_contacts(model);
  ContactModes modes = contacts.all_off();
  modes[contacts.index("right_sole")] = ContactState::sticking(0.0);
  const ContactSensors sensors{contacts, modes};
  std::mt19937 rng(41);
  for (bool feedback : {false, true}) {
    INFO((feedback ? "feedback" : "puppet input alone"));
    BipedGaitController controller(model, contacts, BipedLayout::maeba(), PuppetParameters(), feedback,
                                   WalkingFeedbackParameters(), 0);
    CHECK(controller.leaves_kinematics());
    Data workspace(model), reference(model);
    VectorX tau = VectorX::Zero(model.nv());
    const VectorX q0 = test::maeba_standing(model, 0.5);
    controller.start(0.0, q0, VectorX::Zero(model.nv()), sensors);
    for (int trial = 0; trial < 10; ++trial) {
      const VectorX q = q0 + test::random_vector(model.nq(), rng, 0.05);
      const VectorX v = test::random_vector(model.nv(), rng, 1.0);
      // Kinematics of another state in the workspace first: the controller must replace them.
      forward_kinematics(model, workspace, q0, v);
      controller.torque(0.1 * trial, q, v, sensors, workspace, tau);
      forward_kinematics(model, reference, q);
      for (int b = 1; b < model.nbodies(); ++b) {
        INFO("body " << model.body_name(b));
        CHECK(workspace.body_placement[b].rotation == reference.body_placement[b].rotation);
        CHECK(workspace.body_placement[b].translation == reference.body_placement[b].translation);
        CHECK(workspace.joint_transform[b].rotation == reference.joint_transform[b].rotation);
        CHECK(workspace.joint_transform[b].translation == reference.joint_transform[b].translation);
      }
    }
  }
}
