#include "ppo/dependency_check.hpp"

#include "nn_core/dependency_check.hpp"

namespace ppo {
float nn_core_link_check() {
  return nn_core::eigen_matmul_trace_check();
}
}  // namespace ppo
