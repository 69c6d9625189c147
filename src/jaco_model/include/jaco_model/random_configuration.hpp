#pragma once
// Random joint configurations for tests, benchmarks and sampling-based callers.

#include <Eigen/Core>
#include <random>

#include "jaco_model/model.hpp"

namespace jaco_model {

/// Each q entry uniform within its joint limits; continuous joints within [-pi, pi] (one turn
/// reaches every angle). The mapping from `rng` to doubles is our own, so a seed gives the same
/// configuration with every standard library.
Eigen::VectorXd random_configuration(const Model& model, std::mt19937_64& rng);

}  // namespace jaco_model
