#pragma once
// The tensor: a shared handle to float32 row-major storage, its gradient and its autograd node.

#include <memory>
#include <string>
#include <vector>

#include "nn_core/autograd.hpp"
#include "nn_core/buffer.hpp"
#include "nn_core/generator.hpp"
#include "nn_core/shape.hpp"

namespace nn_core {

/// What a Tensor handle points to. Several handles may share one TensorImpl (like torch::Tensor).
struct TensorImpl {
  Shape shape;
  FloatBuffer data;               // (shape.numel()) values, row-major
  FloatBuffer grad;               // empty until a backward pass reaches this tensor
  bool requires_grad = false;     // leaf: set by the user; op result: any input requires grad
  std::shared_ptr<Node> grad_fn;  // the op that produced this tensor; null for leaves
};

/// A float32 tensor of rank 0 to 4. Copying a Tensor copies the handle, not the data.
/// Ops return new tensors (value semantics); only initialisers and optimisers write in place.
class Tensor {
 public:
  Tensor() = default;
  explicit Tensor(std::shared_ptr<TensorImpl> impl) : impl_(std::move(impl)) {}

  /// Uninitialised values.
  static Tensor empty(const Shape& shape);
  static Tensor zeros(const Shape& shape);
  static Tensor ones(const Shape& shape);
  static Tensor full(const Shape& shape, float value);
  static Tensor scalar(float value);
  /// Throws std::invalid_argument if values.size() != shape.numel().
  static Tensor from_vector(const Shape& shape, const std::vector<float>& values);
  /// Standard normal values.
  static Tensor randn(const Shape& shape, Generator& generator);
  /// Uniform values in [low, high).
  static Tensor uniform(const Shape& shape, float low, float high, Generator& generator);

  bool defined() const { return impl_ != nullptr; }
  const Shape& shape() const { return impl_->shape; }
  int dim() const { return impl_->shape.rank(); }
  /// Size of one dimension; negative axes count from the end.
  int64_t size(int axis) const;
  int64_t numel() const { return static_cast<int64_t>(impl_->data.size()); }

  float* data() { return impl_->data.data(); }
  const float* data() const { return impl_->data.data(); }
  std::vector<float> to_vector() const;
  /// The value of a one-element tensor; throws std::invalid_argument otherwise.
  float item() const;

  bool requires_grad() const { return impl_->requires_grad; }
  /// Marks a leaf tensor as a parameter to differentiate (torch's requires_grad_).
  Tensor& set_requires_grad(bool requires = true);
  bool is_leaf() const { return impl_->grad_fn == nullptr; }

  /// Whether a gradient has been accumulated since the last zero_grad().
  bool has_grad() const { return !impl_->grad.empty(); }
  /// A copy of the gradient as a tensor of the same shape; undefined Tensor if none.
  Tensor grad() const;
  /// The accumulated gradient (shape().numel() floats) or nullptr if none.
  float* grad_data() { return has_grad() ? impl_->grad.data() : nullptr; }
  const float* grad_data() const { return has_grad() ? impl_->grad.data() : nullptr; }
  /// Drops the gradient (torch's zero_grad(set_to_none=true)).
  void zero_grad() { impl_->grad.clear(); }

  /// Back-propagates from this one-element tensor: adds d(this)/d(leaf) into every leaf that
  /// requires grad, then frees the graph (like torch's retain_graph=false).
  void backward() const;

  /// A copy of the values that does not require grad.
  Tensor detach() const;

  TensorImpl* impl() const { return impl_.get(); }
  const std::shared_ptr<TensorImpl>& impl_ptr() const { return impl_; }

 private:
  std::shared_ptr<TensorImpl> impl_;
};

}  // namespace nn_core
