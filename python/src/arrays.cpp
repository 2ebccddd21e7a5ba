#include "arrays.hpp"

#include <sstream>

#include "heeltoe/core/error.hpp"

namespace heeltoe::python {

Eigen::Map<const VectorX> VectorArg::get(const char* argument, const char* function) const {
  if (array.ndim() != 1) {
    std::ostringstream shape;
    for (size_t i = 0; i < array.ndim(); ++i) shape << (i ? ", " : "") << array.shape(i);
    throw ArgumentError(std::string(function) + ": " + argument + " has shape (" + shape.str() +
                        "), expected a vector");
  }
  return Eigen::Map<const VectorX>(array.data(), static_cast<Eigen::Index>(array.shape(0)));
}

OutArray view(const VectorX& x, nb::handle owner) { return vector_view(x.data(), static_cast<size_t>(x.size()), owner); }

OutArray vector_view(const double* data, size_t size, nb::handle owner) {
  const size_t shape[1] = {size};
  return OutArray(data, 1, shape, owner);
}

OutArray view(const double* data, size_t rows, size_t cols, nb::handle owner) {
  const size_t shape[2] = {rows, cols};
  const int64_t strides[2] = {1, static_cast<int64_t>(rows)};
  return OutArray(data, 2, shape, owner, strides);
}

OwnedArray owned_array(std::vector<double>&& values, size_t rows, size_t cols) {
  auto* storage = new std::vector<double>(std::move(values));
  nb::capsule owner(storage, [](void* p) noexcept { delete static_cast<std::vector<double>*>(p); });
  const size_t shape[2] = {rows, cols};
  return OwnedArray(storage->data(), cols == 0 ? 1 : 2, shape, owner);
}

void check_data(const Model& model, const Data& data, const char* function) {
  if (data.tau.size() != model.nv() || static_cast<int>(data.body_placement.size()) != model.nbodies() ||
      static_cast<int>(data.frame_placement.size()) != model.nframes()) {
    std::ostringstream m;
    m << function << ": data was made for another model (nv " << data.tau.size() << ", "
      << data.body_placement.size() << " bodies, " << data.frame_placement.size() << " frames; the model '"
      << model.name() << "' has nv " << model.nv() << ", " << model.nbodies() << " bodies, " << model.nframes()
      << " frames): make it with Data(model)";
    throw ArgumentError(m.str());
  }
}

}  // namespace heeltoe::python

namespace nanobind::detail {

// Contiguous float64 arrays as they are; anything else through numpy.asarray(src, dtype=float64, order=C).
bool type_caster<heeltoe::python::VectorArg>::from_python(handle src, uint32_t flags, cleanup_list* cleanup) noexcept {
  make_caster<heeltoe::python::InArray> direct;
  const uint32_t exact = flags & ~static_cast<uint32_t>(cast_flags::convert);
  if (direct.from_python(src, exact, cleanup)) {
    value.array = direct.value;
    return true;
  }
  if (!(flags & static_cast<uint32_t>(cast_flags::convert))) return false;
  // numpy.asarray(src, dtype="float64", order="C"): keeps the shape (a scalar stays 0-d), copies once.
  object numpy = steal(PyImport_ImportModule("numpy"));
  object converter = numpy.is_valid() ? steal(PyObject_GetAttrString(numpy.ptr(), "asarray")) : object();
  object args = steal(PyTuple_Pack(1, src.ptr()));
  object kwargs = steal(PyDict_New());
  object converted;
  if (converter.is_valid() && args.is_valid() && kwargs.is_valid()) {
    object dtype = steal(PyUnicode_FromString("float64")), order = steal(PyUnicode_FromString("C"));
    if (PyDict_SetItemString(kwargs.ptr(), "dtype", dtype.ptr()) == 0 &&
        PyDict_SetItemString(kwargs.ptr(), "order", order.ptr()) == 0)
      converted = steal(PyObject_Call(converter.ptr(), args.ptr(), kwargs.ptr()));
  }
  if (!converted.is_valid()) {
    PyErr_Clear();
    return false;
  }
  if (!direct.from_python(converted, exact, cleanup)) return false;
  value.array = direct.value;
  return true;
}

}  // namespace nanobind::detail
