#include "nn_core/shape_ops.hpp"

#include <algorithm>
#include <cstring>
#include <functional>
#include <stdexcept>

#include "op_support.hpp"

namespace nn_core {

namespace {

/// A copy of x's values under another shape of equal numel, with the matching backward.
Tensor reshaped_copy(const Tensor& x, const Shape& shape) {
  Tensor out = detail::empty_like_shape(shape);
  std::memcpy(out.data(), x.data(), sizeof(float) * static_cast<size_t>(x.numel()));
  detail::record(
      out,
      [](TensorImpl& output, const auto& inputs) {
        const int64_t n = static_cast<int64_t>(output.grad.size());
        detail::array(detail::grad_target(*inputs[0]), n) += detail::array(output.grad.data(), n);
      },
      x);
  return out;
}

}  // namespace

Tensor reshape(const Tensor& x, const std::vector<int64_t>& dims) {
  detail::require_defined("reshape", x);
  std::vector<int64_t> resolved = dims;
  int64_t known = 1;
  int inferred = -1;
  for (size_t i = 0; i < dims.size(); ++i) {
    if (dims[i] == -1 && inferred < 0) {
      inferred = static_cast<int>(i);
    } else {
      if (dims[i] < 0)
        detail::throw_shape_error("reshape", "dimensions must be >= 0 or one -1", x.shape());
      known *= dims[i];
    }
  }
  if (inferred >= 0 && known > 0) resolved[inferred] = x.numel() / known;
  const Shape shape(resolved);
  if (shape.numel() != x.numel()) {
    detail::throw_shape_error(
        "reshape",
        "cannot hold the " + std::to_string(x.numel()) + " elements of the input in " + shape.str(),
        x.shape());
  }
  return reshaped_copy(x, shape);
}

Tensor squeeze(const Tensor& x, int axis) {
  detail::require_defined("squeeze", x);
  const int a = x.shape().normalize_axis(axis);
  if (x.shape()[a] != 1) {
    detail::throw_shape_error("squeeze", "axis " + std::to_string(axis) + " must have size 1",
                              x.shape());
  }
  return reshaped_copy(x, x.shape().without(a));
}

Tensor unsqueeze(const Tensor& x, int axis) {
  detail::require_defined("unsqueeze", x);
  std::vector<int64_t> dims = x.shape().to_vector();
  const int rank = x.dim() + 1;
  const int a = axis < 0 ? axis + rank : axis;
  if (a < 0 || a >= rank) {
    detail::throw_shape_error("unsqueeze", "axis " + std::to_string(axis) + " out of range",
                              x.shape());
  }
  dims.insert(dims.begin() + a, 1);
  return reshaped_copy(x, Shape(dims));
}

Tensor permute(const Tensor& x, const std::vector<int>& order) {
  detail::require_defined("permute", x);
  const int rank = x.dim();
  std::vector<bool> seen(rank, false);
  if (static_cast<int>(order.size()) != rank) {
    detail::throw_shape_error("permute", "order needs one entry per dimension", x.shape());
  }
  for (int axis : order) {
    if (axis < 0 || axis >= rank || seen[axis]) {
      detail::throw_shape_error("permute", "order must be a permutation of 0..rank-1", x.shape());
    }
    seen[axis] = true;
  }
  // Pad to rank 4 with leading unit dimensions; src_stride[i] is the input stride of output dim i.
  int64_t in_stride[Shape::kMaxRank];
  int64_t stride = 1;
  for (int i = rank - 1; i >= 0; --i) {
    in_stride[i] = stride;
    stride *= x.shape()[i];
  }
  int64_t dims[Shape::kMaxRank] = {1, 1, 1, 1};
  int64_t src_stride[Shape::kMaxRank] = {0, 0, 0, 0};
  std::vector<int64_t> out_dims(rank);
  const int pad = Shape::kMaxRank - rank;
  for (int i = 0; i < rank; ++i) {
    out_dims[i] = x.shape()[order[i]];
    dims[pad + i] = out_dims[i];
    src_stride[pad + i] = in_stride[order[i]];
  }
  Tensor out = detail::empty_like_shape(Shape(out_dims));
  struct Plan {
    int64_t dims[Shape::kMaxRank];
    int64_t src[Shape::kMaxRank];
  } plan;
  std::copy(dims, dims + Shape::kMaxRank, plan.dims);
  std::copy(src_stride, src_stride + Shape::kMaxRank, plan.src);
  auto for_each = [](const Plan& p, auto&& f) {
    int64_t o = 0;
    for (int64_t i0 = 0; i0 < p.dims[0]; ++i0)
      for (int64_t i1 = 0; i1 < p.dims[1]; ++i1)
        for (int64_t i2 = 0; i2 < p.dims[2]; ++i2) {
          int64_t s = i0 * p.src[0] + i1 * p.src[1] + i2 * p.src[2];
          for (int64_t i3 = 0; i3 < p.dims[3]; ++i3, ++o, s += p.src[3]) f(o, s);
        }
  };
  const float* px = x.data();
  float* po = out.data();
  for_each(plan, [&](int64_t o, int64_t s) { po[o] = px[s]; });
  detail::record(
      out,
      [plan, for_each](TensorImpl& output, const auto& inputs) {
        float* gx = detail::grad_target(*inputs[0]);
        const float* g = output.grad.data();
        for_each(plan, [&](int64_t o, int64_t s) { gx[s] += g[o]; });
      },
      x);
  return out;
}

Tensor transpose(const Tensor& x, int axis0, int axis1) {
  detail::require_defined("transpose", x);
  std::vector<int> order(x.dim());
  for (int i = 0; i < x.dim(); ++i) order[i] = i;
  std::swap(order[x.shape().normalize_axis(axis0)], order[x.shape().normalize_axis(axis1)]);
  return permute(x, order);
}

Tensor slice(const Tensor& x, int axis, int64_t start, int64_t end) {
  detail::require_defined("slice", x);
  const int a = x.shape().normalize_axis(axis);
  const int64_t n = x.shape()[a];
  if (start < 0 || end > n || start > end) {
    detail::throw_shape_error("slice",
                              "range [" + std::to_string(start) + ", " + std::to_string(end) +
                                  ") invalid on axis " + std::to_string(axis),
                              x.shape());
  }
  const int64_t outer = x.shape().outer(a);
  const int64_t inner = x.shape().inner(a);
  const int64_t len = end - start;
  Tensor out = detail::empty_like_shape(x.shape().with(a, len));
  for (int64_t o = 0; o < outer; ++o) {
    std::memcpy(out.data() + o * len * inner, x.data() + (o * n + start) * inner,
                sizeof(float) * static_cast<size_t>(len * inner));
  }
  detail::record(
      out,
      [outer, inner, n, start, len](TensorImpl& output, const auto& inputs) {
        float* gx = detail::grad_target(*inputs[0]);
        for (int64_t o = 0; o < outer; ++o) {
          detail::array(gx + (o * n + start) * inner, len * inner) +=
              detail::array(output.grad.data() + o * len * inner, len * inner);
        }
      },
      x);
  return out;
}

Tensor cat(const std::vector<Tensor>& tensors, int axis) {
  if (tensors.empty()) throw std::invalid_argument("cat: needs at least one tensor");
  for (const Tensor& t : tensors) detail::require_defined("cat", t);
  const Shape& first = tensors[0].shape();
  const int a = first.normalize_axis(axis);
  int64_t total = 0;
  bool record = false;
  for (const Tensor& t : tensors) {
    if (t.dim() != first.rank() || t.shape().with(a, first[a]) != first) {
      throw std::invalid_argument("cat: shapes " + first.str() + " and " + t.shape().str() +
                                  " differ outside axis " + std::to_string(axis));
    }
    total += t.shape()[a];
    record = record || t.requires_grad();
  }
  const int64_t outer = first.outer(a);
  const int64_t inner = first.inner(a);
  Tensor out = detail::empty_like_shape(first.with(a, total));
  int64_t offset = 0;
  std::vector<int64_t> offsets;
  for (const Tensor& t : tensors) {
    const int64_t len = t.shape()[a];
    for (int64_t o = 0; o < outer; ++o) {
      std::memcpy(out.data() + (o * total + offset) * inner, t.data() + o * len * inner,
                  sizeof(float) * static_cast<size_t>(len * inner));
    }
    offsets.push_back(offset);
    offset += len;
  }
  if (!record || !grad_mode_enabled()) return out;
  auto node = std::make_shared<detail::FunctionNode<
      std::function<void(TensorImpl&, const std::vector<std::shared_ptr<TensorImpl>>&)>>>(
      [outer, inner, total, offsets, a](TensorImpl& output,
                                        const std::vector<std::shared_ptr<TensorImpl>>& inputs) {
        for (size_t i = 0; i < inputs.size(); ++i) {
          float* gx = detail::grad_target(*inputs[i]);
          if (gx == nullptr) continue;
          const int64_t len = inputs[i]->shape[a];
          for (int64_t o = 0; o < outer; ++o) {
            detail::array(gx + o * len * inner, len * inner) +=
                detail::array(output.grad.data() + (o * total + offsets[i]) * inner, len * inner);
          }
        }
      });
  for (const Tensor& t : tensors) node->inputs.push_back(t.impl_ptr());
  out.impl()->requires_grad = true;
  out.impl()->grad_fn = std::move(node);
  return out;
}

Tensor index_select(const Tensor& x, const std::vector<int64_t>& indices) {
  detail::require_defined("index_select", x);
  if (x.dim() < 1) detail::throw_shape_error("index_select", "needs rank >= 1", x.shape());
  const int64_t rows = x.size(0);
  const int64_t inner = x.shape().inner(0);
  for (int64_t i : indices) {
    if (i < 0 || i >= rows) {
      detail::throw_shape_error(
          "index_select",
          "index " + std::to_string(i) + " outside [0, " + std::to_string(rows) + ")", x.shape());
    }
  }
  Tensor out = detail::empty_like_shape(x.shape().with(0, static_cast<int64_t>(indices.size())));
  for (size_t r = 0; r < indices.size(); ++r) {
    std::memcpy(out.data() + r * inner, x.data() + indices[r] * inner,
                sizeof(float) * static_cast<size_t>(inner));
  }
  detail::record(
      out,
      [indices, inner](TensorImpl& output, const auto& inputs) {
        float* gx = detail::grad_target(*inputs[0]);
        for (size_t r = 0; r < indices.size(); ++r) {
          detail::array(gx + indices[r] * inner, inner) +=
              detail::array(output.grad.data() + r * inner, inner);
        }
      },
      x);
  return out;
}

}  // namespace nn_core
