// The sensors a Python controller is given (the contacts committed at the last event), bound as ContactSensors.
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "bindings.hpp"
#include "python_controller.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace heeltoe::python {

void bind_controller(nb::module_& m) {
  nb::class_<SensorsView>(m, "ContactSensors",
                          "What a controller senses: the contacts and their modes committed at the last event. Valid "
                          "during the call it is given to only.")
      .def_prop_ro("names", [](const SensorsView& s) {
        std::vector<std::string> names;
        for (const Contact& c : s.get().contacts.contacts()) names.push_back(c.name);
        return names;
      }, "the contacts, in the set's order")
      .def_prop_ro("modes", [](const SensorsView& s) { return s.get().committed; }, "one ContactState per contact")
      .def("mode", [](const SensorsView& s, const std::string& contact) {
        const ContactSensors& sensors = s.get();
        return sensors.committed[sensors.contacts.index(contact)].mode;
      }, "contact"_a, "The committed mode of a contact by name (ArgumentError naming an unknown one).")
      .def("touching", [](const SensorsView& s, const std::string& contact) {
        const ContactSensors& sensors = s.get();
        return sensors.committed[sensors.contacts.index(contact)].active();
      }, "contact"_a, "Whether the contact is on the ground (sticking or sliding).")
      .def("describe", [](const SensorsView& s) { return s.get().contacts.describe(s.get().committed); });
}

}  // namespace heeltoe::python
