// Products with a transform whose rotation turns about a coordinate axis (RBDA §4.2: the joint transform of a
// revolute joint about x, y or z whose placement does not rotate).
//
// Such a rotation R (R e_k = e_k; the identity is the turn by 0) has four entries that are not 0 or 1: with
// i = k+1, j = k+2 (mod 3), R_ii = R_jj = cos θ, R_ji = −R_ij = sin θ. The functions here read those four from R and
// skip the products with the zeros and the one; the rest is the general product's arithmetic, so that without fused
// multiply-adds the results are bit for bit those of Transform's own members (tests/test_axis_rotation.cpp).
#pragma once

#include "heeltoe/spatial/transform.hpp"

namespace heeltoe {

namespace detail {

// set_product_about_axis for a compile-time axis K: constant column indices, straight-line code.
template <int K>
inline void set_product_about_axis(const Transform& a, const Transform& b, Transform& out) {
  constexpr int i = (K + 1) % 3, j = (K + 2) % 3;
  const Matrix3& ra = a.rotation;
  const Matrix3& rb = b.rotation;
  out.rotation.col(K) = ra.col(K);
  out.rotation.col(i) = ra.col(i) * rb(i, i) + ra.col(j) * rb(j, i);
  out.rotation.col(j) = ra.col(i) * rb(i, j) + ra.col(j) * rb(j, j);
  out.translation.noalias() = ra * b.translation;
  out.translation += a.translation;
}

}  // namespace detail

// out = a · b (Transform::set_product) when b's rotation turns about e_k: a's rotation times b's is a's column k and
// two mixtures of its columns i and j. `out` must be neither a nor b.
inline void set_product_about_axis(const Transform& a, const Transform& b, int k, Transform& out) {
  switch (k) {
    case 0: return detail::set_product_about_axis<0>(a, b, out);
    case 1: return detail::set_product_about_axis<1>(a, b, out);
    default: return detail::set_product_about_axis<2>(a, b, out);
  }
}

}  // namespace heeltoe
