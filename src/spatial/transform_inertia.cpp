// Out-of-line parts of the spatial algebra: RPY rotations, inertia sums and transforms of 6×6 inertias.
#include "heeltoe/spatial/inertia.hpp"
#include "heeltoe/spatial/transform.hpp"

namespace heeltoe {

Transform Transform::from_rpy(const Vector3& rpy, const Vector3& p) {
  // URDF convention: fixed-axis roll (x), then pitch (y), then yaw (z): R = Rz Ry Rx.
  const Matrix3 r = (Eigen::AngleAxisd(rpy.z(), Vector3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vector3::UnitY()) *
                     Eigen::AngleAxisd(rpy.x(), Vector3::UnitX()))
                        .toRotationMatrix();
  return Transform(r, p);
}

namespace {

// R S Rᵀ for a symmetric S: T = R S, then the six distinct entries of T Rᵀ.
Matrix3 rotate_symmetric(const Matrix3& r, const Matrix3& s) {
  const Matrix3 t = r * s;
  Matrix3 out;
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) out(i, j) = out(j, i) = t.row(i).dot(r.row(j));
  return out;
}

// p× M, column by column.
Matrix3 skew_times(const Vector3& p, const Matrix3& m) {
  Matrix3 out;
  for (int j = 0; j < 3; ++j) out.col(j) = p.cross(m.col(j));
  return out;
}

}  // namespace

void Transform::add_act_inertia(const Matrix6& in, Matrix6& sum) const {
  // Rotate each 3×3 block: Y_ij = R A_ij Rᵀ (Y_11 and Y_22 symmetric).
  const Matrix3& r = rotation;
  const Matrix3 y11 = rotate_symmetric(r, in.topLeftCorner<3, 3>());
  const Matrix3 y12 = r * in.topRightCorner<3, 3>() * r.transpose();
  const Matrix3 y22 = rotate_symmetric(r, in.bottomRightCorner<3, 3>());
  // Shift to a's origin: T Y Tᵀ with T = [1 p×; 0 1], p×ᵀ = −p×:
  //   out_22 = Y_22,  out_12 = C = Y_12 + p× Y_22,  out_11 = Y_11 + p× Y_21 − C p×   (symmetric).
  const Vector3& p = translation;
  const Matrix3 c = y12 + skew_times(p, y22);
  const Matrix3 p_y21 = skew_times(p, y12.transpose());
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) {
      // (C p×)_ij = (C.row(i) × p)_j.
      const double c_px = c(i, (j + 1) % 3) * p[(j + 2) % 3] - c(i, (j + 2) % 3) * p[(j + 1) % 3];
      const double e = y11(i, j) + p_y21(i, j) - c_px;
      sum(i, j) += e;
      if (i != j) sum(j, i) += e;
    }
  sum.topRightCorner<3, 3>() += c;
  sum.bottomLeftCorner<3, 3>() += c.transpose();
  sum.bottomRightCorner<3, 3>() += y22;
}

Inertia Inertia::rod(double m, double l, const Vector3& axis) {
  // Thin uniform rod: I_c = m l² / 12 about any axis perpendicular to the rod.
  const Vector3 u = axis.normalized();
  const Matrix3 ic = (m * l * l / 12.0) * (Matrix3::Identity() - u * u.transpose());
  return Inertia(m, 0.5 * l * u, ic);
}

Matrix6 Inertia::matrix() const {
  const Matrix3 cx = skew(com);
  Matrix6 i;
  i.topLeftCorner<3, 3>() = rotational + mass * cx * cx.transpose();
  i.topRightCorner<3, 3>() = mass * cx;
  i.bottomLeftCorner<3, 3>() = mass * cx.transpose();
  i.bottomRightCorner<3, 3>() = mass * Matrix3::Identity();
  return i;
}

Inertia Inertia::operator+(const Inertia& o) const {
  const double m = mass + o.mass;
  if (m <= 0.0) return Inertia(0.0, Vector3::Zero(), rotational + o.rotational);
  const Vector3 c = (mass * com + o.mass * o.com) / m;
  // Parallel-axis theorem: I_c' = I_c + m (|d|² 1 − d dᵀ), d = c_body − c.
  auto shift = [](double mi, const Vector3& d) {
    return Matrix3(mi * (d.squaredNorm() * Matrix3::Identity() - d * d.transpose()));
  };
  return Inertia(m, c, rotational + shift(mass, com - c) + o.rotational + shift(o.mass, o.com - c));
}

}  // namespace heeltoe
