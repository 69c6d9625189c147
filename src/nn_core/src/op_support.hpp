#pragma once
// Internal helpers shared by the op implementations: result allocation, Eigen views, recording.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>

#include "nn_core/tensor.hpp"

namespace nn_core::detail {

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using MatrixMap = Eigen::Map<RowMatrix>;
using ConstMatrixMap = Eigen::Map<const RowMatrix>;
using ArrayMap = Eigen::Map<Eigen::ArrayXf>;
using ConstArrayMap = Eigen::Map<const Eigen::ArrayXf>;

inline MatrixMap matrix(float* p, int64_t rows, int64_t cols) {
  return MatrixMap(p, rows, cols);
}
inline ConstMatrixMap matrix(const float* p, int64_t rows, int64_t cols) {
  return ConstMatrixMap(p, rows, cols);
}
inline Eigen::Map<const Eigen::RowVectorXf> row_vector(const float* p, int64_t n) {
  return Eigen::Map<const Eigen::RowVectorXf>(p, n);
}
inline ArrayMap array(float* p, int64_t n) {
  return ArrayMap(p, n);
}
inline ConstArrayMap array(const float* p, int64_t n) {
  return ConstArrayMap(p, n);
}

/// A tensor with uninitialised values that does not (yet) require grad.
inline Tensor empty_like_shape(const Shape& shape) {
  auto impl = std::make_shared<TensorImpl>();
  impl->shape = shape;
  impl->data.resize(static_cast<size_t>(shape.numel()));
  return Tensor(std::move(impl));
}

/// Whether an op on these inputs must be recorded for backward.
template <class... Tensors>
bool should_record(const Tensors&... inputs) {
  return grad_mode_enabled() && (inputs.requires_grad() || ...);
}

/// The gradient buffer of `input` to accumulate into (zero-filled on first use), or nullptr when
/// the input does not require grad.
inline float* grad_target(TensorImpl& input) {
  if (!input.requires_grad) return nullptr;
  if (input.grad.empty()) input.grad.assign(input.data.size(), 0.0f);
  return input.grad.data();
}

template <class Backward>
class FunctionNode final : public Node {
 public:
  explicit FunctionNode(Backward backward) : backward_(std::move(backward)) {}
  void backward(TensorImpl& output) override { backward_(output, inputs); }

 private:
  Backward backward_;
};

/// Attaches `backward(output, inputs)` to `output` when grad mode is on and an input requires
/// grad. `backward` reads output.grad and adds into grad_target(*inputs[i]). It must not capture
/// `output` itself (that would be a reference cycle); it receives it as an argument.
template <class Backward, class... Tensors>
void record(Tensor& output, Backward&& backward, const Tensors&... inputs) {
  if (!should_record(inputs...)) return;
  auto node =
      std::make_shared<FunctionNode<std::decay_t<Backward>>>(std::forward<Backward>(backward));
  node->inputs.reserve(sizeof...(inputs));
  (node->inputs.push_back(inputs.impl_ptr()), ...);
  output.impl()->requires_grad = true;
  output.impl()->grad_fn = std::move(node);
}

/// Throws std::invalid_argument "<op>: <what> (got <shape>)".
[[noreturn]] void throw_shape_error(const std::string& op, const std::string& what,
                                    const Shape& got);
/// Throws unless `tensor` is defined.
void require_defined(const std::string& op, const Tensor& tensor);

}  // namespace nn_core::detail
