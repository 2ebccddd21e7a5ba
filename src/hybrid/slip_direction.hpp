// The friction direction of a sliding spatial contact while its slip turns. Private to src/hybrid.
//
// A spatial contact that slides feels f_t = −K f_n û with û the direction of its slip velocity v_t at the current
// state, so û turns as the slip turns. The mode keeps û₀, the direction committed at the last event, and the
// right-hand side takes
//
//   û(v_t) = (s v_t + δ û₀) / |s v_t + δ û₀|,   s = sign(v_t · û₀)
//
// While the mode holds (its slip witness v_t · û₀ > 0) s = 1, and û is the slip direction up to an angle below
// δ / |v_t| (δ = EventTolerances::velocity, 1e-8 m/s by default, the mode choice's velocity slack: speeds below it
// count as not slipping). The δ term
// makes û well defined where the slip starts from rest (v_t of rounding size, pointing anywhere: û = û₀, the
// direction the mode choice chose from the slip acceleration). Beyond the slip witness's zero (only visited by an
// integrator's step that crosses it) s = −1 continues û smoothly along a slip that passes through zero, as the
// sagittal mode keeps its direction s past its stop: the integrators locate the stop on a smooth right-hand side.
// s v_t · û₀ + δ ≥ δ > 0, so the denominator never vanishes.
#pragma once

#include "heeltoe/spatial/types.hpp"

namespace heeltoe::detail {

// (A contact the mode choice lets slide with a slip, and a sole's spin ρ |ω·n|, below the same slack starts from
// rest: its tangential velocity is projected to zero at the reset, settle_slip_onsets, so that û starts as û₀
// rather than along a leftover of rounding or root size.)
// The slip turn witness û · û₀ − cos 60°: re-anchored before the slip has turned by 60° from û₀, so that
// v_t · û₀ ≥ ½ |v_t| > 0 while the slip lasts and the slip witness reaches zero only where the slip speed does.
constexpr double kSlipTurnCosine = 0.5;

// û(v_t) for the committed direction û₀ (unit, in the tangent plane) and δ (m/s): a unit vector of the same plane.
inline Vector3 sliding_direction(const Vector3& tangential_velocity, const Vector3& committed, double delta) {
  const double along = tangential_velocity.dot(committed);
  const Vector3 w = (along >= 0.0 ? 1.0 : -1.0) * tangential_velocity + delta * committed;
  return w / w.norm();
}

}  // namespace heeltoe::detail
