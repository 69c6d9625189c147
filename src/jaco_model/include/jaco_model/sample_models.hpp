#pragma once
// Small built-in models for tests and examples; no files needed.

#include "jaco_model/model.hpp"

namespace jaco_model::sample {

/// Three revolute joints about z in the x-y plane, link lengths 1, 0.5 and 0.25 m along x, limits
/// +-2.5 rad; frame "tip" at the end of the last link.
Model planar_3dof();

}  // namespace jaco_model::sample
