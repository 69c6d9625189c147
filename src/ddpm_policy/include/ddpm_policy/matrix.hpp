#pragma once
// The dense float matrix every ddpm_policy interface exchanges.
#include <Eigen/Core>

namespace ddpm_policy {

/// Row-major float32 matrix. Sequences are stored with one time step per row: an action chunk
/// batch of B sequences of Tp steps is a (B*Tp, Da) matrix, sequence b occupying rows
/// [b*Tp, (b+1)*Tp).
using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

}  // namespace ddpm_policy
