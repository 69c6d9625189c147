#include "gemm_config.hpp"

#include <Eigen/Core>

namespace nn_core::detail {

void configure_gemm() {
  static const bool configured = [] {
    Eigen::setCpuCacheSizes(32 * 1024, 256 * 1024, 1024 * 1024);
    return true;
  }();
  (void)configured;
}

}  // namespace nn_core::detail
