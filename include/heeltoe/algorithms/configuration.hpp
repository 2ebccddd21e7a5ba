// Configuration-space operations: q lives on a manifold when the model has a floating base (unit quaternion).
#pragma once

#include <random>

#include "heeltoe/algorithms/arguments.hpp"
#include "heeltoe/model/model.hpp"

namespace heeltoe {

// q ⊕ v·dt (nq): vector addition on 1-DOF joints; the SE(3) exponential of the body twist on a floating base.
VectorX integrate(const Model& model, ConstVectorRef q, ConstVectorRef v, double dt = 1.0);
// q1 ⊖ q0 (nv): the velocity that integrate() for unit time takes from q0 to q1 (SE(3) logarithm on a base).
VectorX difference(const Model& model, ConstVectorRef q0, ConstVectorRef q1);
// Puts every floating-base quaternion back on the unit sphere (a zero quaternion throws).
void normalize(const Model& model, Eigen::Ref<VectorX> q);
// q̇ (nq) from v (nv): joint rates for 1-DOF joints; ṗ = R v and the quaternion rate ½ q ⊗ (ω, 0) for a base.
VectorX configuration_rate(const Model& model, ConstVectorRef q, ConstVectorRef v);
// The same into `qdot` (nq), without allocation (the right-hand side of a simulation on a floating base).
void configuration_rate(const Model& model, ConstVectorRef q, ConstVectorRef v, Eigen::Ref<VectorX> qdot);
// A configuration drawn uniformly within finite joint limits (else within ±π or ±1 m) and a random unit
// quaternion with a base position in ±1 m.
VectorX random_configuration(const Model& model, std::mt19937& rng);

}  // namespace heeltoe
