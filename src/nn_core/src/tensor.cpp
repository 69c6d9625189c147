#include "nn_core/tensor.hpp"

#include <algorithm>
#include <stdexcept>
#include <unordered_set>

#include "op_support.hpp"

namespace nn_core {

namespace detail {
void throw_shape_error(const std::string& op, const std::string& what, const Shape& got) {
  throw std::invalid_argument(op + ": " + what + " (got " + got.str() + ")");
}
void require_defined(const std::string& op, const Tensor& tensor) {
  if (!tensor.defined()) throw std::invalid_argument(op + ": tensor is undefined");
}
}  // namespace detail

Tensor Tensor::empty(const Shape& shape) {
  return detail::empty_like_shape(shape);
}

Tensor Tensor::zeros(const Shape& shape) {
  return full(shape, 0.0f);
}

Tensor Tensor::ones(const Shape& shape) {
  return full(shape, 1.0f);
}

Tensor Tensor::full(const Shape& shape, float value) {
  Tensor t = empty(shape);
  std::fill(t.impl_->data.begin(), t.impl_->data.end(), value);
  return t;
}

Tensor Tensor::scalar(float value) {
  return full(Shape{}, value);
}

Tensor Tensor::from_vector(const Shape& shape, const std::vector<float>& values) {
  if (static_cast<int64_t>(values.size()) != shape.numel()) {
    throw std::invalid_argument("Tensor::from_vector: shape " + shape.str() + " needs " +
                                std::to_string(shape.numel()) + " values, got " +
                                std::to_string(values.size()));
  }
  Tensor t = empty(shape);
  std::copy(values.begin(), values.end(), t.impl_->data.begin());
  return t;
}

Tensor Tensor::randn(const Shape& shape, Generator& generator) {
  Tensor t = empty(shape);
  for (float& v : t.impl_->data) v = generator.normal();
  return t;
}

Tensor Tensor::uniform(const Shape& shape, float low, float high, Generator& generator) {
  Tensor t = empty(shape);
  for (float& v : t.impl_->data) v = low + (high - low) * generator.uniform();
  return t;
}

int64_t Tensor::size(int axis) const {
  return shape()[shape().normalize_axis(axis)];
}

std::vector<float> Tensor::to_vector() const {
  return std::vector<float>(impl_->data.begin(), impl_->data.end());
}

float Tensor::item() const {
  if (numel() != 1) {
    throw std::invalid_argument("Tensor::item: needs exactly one element (got shape " +
                                shape().str() + ")");
  }
  return impl_->data[0];
}

Tensor& Tensor::set_requires_grad(bool requires) {
  if (!is_leaf()) {
    throw std::logic_error("Tensor::set_requires_grad: only leaf tensors can change it");
  }
  impl_->requires_grad = requires;
  return *this;
}

Tensor Tensor::grad() const {
  if (!has_grad()) return Tensor();
  Tensor g = empty(shape());
  std::copy(impl_->grad.begin(), impl_->grad.end(), g.impl_->data.begin());
  return g;
}

Tensor Tensor::detach() const {
  Tensor copy = empty(shape());
  std::copy(impl_->data.begin(), impl_->data.end(), copy.impl_->data.begin());
  return copy;
}

void Tensor::backward() const {
  if (numel() != 1) {
    throw std::invalid_argument("Tensor::backward: needs a one-element tensor (got shape " +
                                shape().str() + ")");
  }
  if (!requires_grad()) {
    throw std::logic_error("Tensor::backward: the tensor does not require grad");
  }
  // Post-order depth-first walk gives inputs before outputs; run backward in reverse.
  std::vector<std::shared_ptr<TensorImpl>> order;
  std::unordered_set<const TensorImpl*> visited;
  std::vector<std::pair<std::shared_ptr<TensorImpl>, size_t>> stack;
  stack.emplace_back(impl_, 0);
  visited.insert(impl_.get());
  while (!stack.empty()) {
    auto& [node_impl, next_input] = stack.back();
    const Node* node = node_impl->grad_fn.get();
    if (node != nullptr && next_input < node->inputs.size()) {
      const std::shared_ptr<TensorImpl>& input = node->inputs[next_input++];
      if (input->requires_grad && visited.insert(input.get()).second) {
        stack.emplace_back(input, 0);
      }
      continue;
    }
    order.push_back(node_impl);
    stack.pop_back();
  }
  detail::grad_target(*impl_)[0] += 1.0f;
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    TensorImpl& t = **it;
    if (t.grad_fn == nullptr) continue;
    if (!t.grad.empty()) t.grad_fn->backward(t);
    t.grad_fn.reset();
    t.grad = FloatBuffer();
  }
}

}  // namespace nn_core
