#include "ddpm_policy/dependency_check.hpp"

#include "nn_core/dependency_check.hpp"

namespace ddpm_policy {
float nn_core_link_check() {
  return nn_core::eigen_matmul_trace_check();
}
}  // namespace ddpm_policy
