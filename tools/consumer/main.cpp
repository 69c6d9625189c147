// Links nn_core and ppo from their install space and exercises one call of each.
#include <cstdio>

#include "nn_core/dependency_check.hpp"
#include "ppo/dependency_check.hpp"

int main() {
  const float a = nn_core::eigen_matmul_trace_check();
  const float b = ppo::nn_core_link_check();
  std::printf("consumer: nn_core %.1f, ppo %.1f\n", a, b);
  return (a == 91.0f && b == 91.0f) ? 0 : 1;
}
