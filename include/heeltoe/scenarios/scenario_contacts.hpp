// The contact set a scenario describes, for its walker and for whoever reads its runs (heeltoe view): the biped's
// soles (each followed by its heel and toe points), then the listed contacts in order — sagittal on a planar base,
// spatial on a floating one (a sole then a rectangle or a polygon with its edges and corners). The state CSV's
// f.<contact> columns follow this order.
#pragma once

#include "heeltoe/contact/contact_set.hpp"
#include "heeltoe/scenarios/walk_scenario.hpp"

namespace heeltoe {

// Throws ScenarioError naming the scenario and the contact when a frame is missing, a name is taken or the contact
// set refuses a contact (a polygon that is not convex, …).
ContactSet scenario_contacts(const WalkScenario& scenario, const Model& model);

}  // namespace heeltoe
