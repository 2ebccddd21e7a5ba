// heeltoe._heeltoe: the C++ library's public API for Python (docs/python.md). The package heeltoe re-exports it and
// adds the tables (pandas) and the studies (Dask).
#include "bindings.hpp"

NB_MODULE(_heeltoe, m) {
  m.doc() = "heeltoe: dynamics of walking robots with flat feet (the C++ library's API; docs/python.md)";
  heeltoe::python::bind_errors(m);
  heeltoe::python::bind_model(m);
  heeltoe::python::bind_algorithms(m);
  heeltoe::python::bind_kinematics(m);
  heeltoe::python::bind_contact(m);
  heeltoe::python::bind_controller(m);
  heeltoe::python::bind_scenarios(m);
}
