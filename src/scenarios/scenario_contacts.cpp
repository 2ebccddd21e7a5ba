// The contact set of a scenario (scenario_contacts.hpp).
#include "heeltoe/scenarios/scenario_contacts.hpp"

#include "heeltoe/core/error.hpp"

namespace heeltoe {

namespace {

// One listed contact: sagittal on a planar base; spatial on a floating one.
void add_listed_contact(const WalkScenario& s, const Model& model, const WalkScenario::ContactSpec& c,
                        ContactSet& contacts) {
  const bool spatial = s.base == Base::Floating;
  if (c.kind == ContactKind::Point)
    contacts.add_point(model, c.name, c.frame, spatial ? ContactSpace::Spatial : ContactSpace::Sagittal);
  else if (!spatial) contacts.add_sole(model, c.name, c.frame, c.heel, c.toe);
  else if (!c.polygon.empty()) contacts.add_sole_polygon(model, c.name, c.frame, c.polygon);
  else contacts.add_sole_rectangle(model, c.name, c.frame, c.heel, c.toe, c.right, c.left);
}

}  // namespace

ContactSet scenario_contacts(const WalkScenario& s, const Model& model) {
  ContactSet contacts;
  for (int leg = 0; leg < (s.biped ? 2 : 0); ++leg) {
    const BipedLeg& l = s.layout.legs[leg];
    contacts.add_sole(model, l.contact, l.sole, s.sole_heel, s.sole_toe);
  }
  for (const WalkScenario::ContactSpec& c : s.contacts) {
    const std::string where = s.source + ": [contacts] " + c.name + ": ";
    if (!model.has_frame(c.frame))
      throw ScenarioError(where + "no frame '" + c.frame + "' in model '" + model.name() + "'");
    if (contacts.has(c.name)) throw ScenarioError(where + "the name is taken");
    try {
      add_listed_contact(s, model, c, contacts);
    } catch (const ArgumentError& e) {
      throw ScenarioError(where + e.what());
    }
  }
  return contacts;
}

}  // namespace heeltoe
