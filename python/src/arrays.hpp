// NumPy arrays in and out of the binding. A vector argument is taken without a copy when it is a contiguous float64
// array (any other array-like is converted once, as numpy.asarray(x, float64, order='C') would); results that live in
// Data's workspaces are handed out as read-only views owned by the Data object, the way the C++ functions return a
// reference into data.
#pragma once

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include "heeltoe/model/data.hpp"

namespace heeltoe::python {

namespace nb = nanobind;

using InArray = nb::ndarray<const double, nb::c_contig, nb::device::cpu>;
using OutArray = nb::ndarray<nb::numpy, const double>;
using OwnedArray = nb::ndarray<nb::numpy, double>;

// A vector argument: any array-like of numbers, seen as float64.
struct VectorArg {
  InArray array;
  // The vector (no copy), after checking that it is one-dimensional: ArgumentError "<function>: <argument> has
  // shape (2, 3), expected a vector" otherwise (sizes and finiteness are then checked by the C++ function).
  Eigen::Map<const VectorX> get(const char* argument, const char* function) const;
};

// Read-only views of a workspace owned by `owner` (the Python object of the Data that holds it).
OutArray view(const VectorX& x, nb::handle owner);
OutArray vector_view(const double* data, size_t size, nb::handle owner);
// A column-major rows × cols block at `data` (an Eigen matrix's storage).
OutArray view(const double* data, size_t rows, size_t cols, nb::handle owner);
template <class Matrix>
OutArray matrix_view(const Matrix& m, nb::handle owner) {
  static_assert(!Matrix::IsRowMajor, "column-major storage expected");
  return view(m.data(), static_cast<size_t>(m.rows()), static_cast<size_t>(m.cols()), owner);
}

// A new array that owns a copy of `values` (rows × cols, row-major; cols = 0 for a vector).
OwnedArray owned_array(std::vector<double>&& values, size_t rows, size_t cols);

// ArgumentError "<function>: data was made for another model (…)" unless `data` was sized for `model`: a Data of
// another model would be read and written out of its bounds.
void check_data(const Model& model, const Data& data, const char* function);

}  // namespace heeltoe::python

namespace nanobind::detail {

template <>
struct type_caster<heeltoe::python::VectorArg> {
  NB_TYPE_CASTER(heeltoe::python::VectorArg, const_name("numpy.typing.ArrayLike"))
  bool from_python(handle src, uint32_t flags, cleanup_list* cleanup) noexcept;
  static handle from_cpp(const heeltoe::python::VectorArg&, rv_policy, cleanup_list*) noexcept {
    return none().release();
  }
};

}  // namespace nanobind::detail
