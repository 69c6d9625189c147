#pragma once
// Proves the package links nn_core (replaced as the package grows).
namespace ppo {
/// Returns nn_core's Eigen matmul check, seen through the ppo library.
float nn_core_link_check();
}  // namespace ppo
