#pragma once
// Eigen's GEMM blocking depends on the cache sizes it detects; on this machine class it reads a
// bogus L3 of ~500 MB and picks blocks that run at a third of the speed (measured: 37 vs 157
// GFLOP/s for 512x256x256). nn_core sets sizes that suit its small matrices once, before its first
// product.

namespace nn_core::detail {

/// Sets Eigen's cache sizes (L1 32 KiB, L2 256 KiB, L3 1 MiB) the first time it is called.
void configure_gemm();

}  // namespace nn_core::detail
