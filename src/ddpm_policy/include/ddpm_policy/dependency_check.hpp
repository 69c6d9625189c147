#pragma once
// Proves the package links nn_core (replaced as the package grows).
namespace ddpm_policy {
/// Returns nn_core's Eigen matmul check, seen through the ddpm_policy library.
float nn_core_link_check();
}  // namespace ddpm_policy
