#include "nn_core/softmax.hpp"

#include <stdexcept>

#include "op_support.hpp"
#include "softmax_rows.hpp"

namespace nn_core {

namespace {

Tensor softmax_impl(const char* name, const Tensor& x, const Tensor& mask) {
  detail::require_defined(name, x);
  if (x.dim() < 1) detail::throw_shape_error(name, "needs rank >= 1", x.shape());
  const int64_t n = x.shape().back();
  const int64_t rows = n == 0 ? 0 : x.numel() / n;
  int64_t mask_rows = 1;
  if (mask.defined()) {
    bool suffix = mask.dim() >= 1 && mask.dim() <= x.dim();
    for (int i = 1; suffix && i <= mask.dim(); ++i) {
      suffix = mask.shape()[mask.dim() - i] == x.shape()[x.dim() - i];
    }
    if (!suffix) {
      throw std::invalid_argument(std::string(name) + ": mask " + mask.shape().str() +
                                  " must equal the trailing dimensions of the input " +
                                  x.shape().str());
    }
    mask_rows = mask.numel() / n;
  }
  Tensor out = detail::empty_like_shape(x.shape());
  std::copy(x.data(), x.data() + x.numel(), out.data());
  for (int64_t r = 0; r < rows; ++r) {
    detail::softmax_row(out.data() + r * n, n,
                        mask.defined() ? mask.data() + (r % mask_rows) * n : nullptr);
  }
  detail::record(
      out,
      [rows, n](TensorImpl& output, const auto& inputs) {
        float* gx = detail::grad_target(*inputs[0]);
        for (int64_t r = 0; r < rows; ++r) {
          detail::softmax_row_backward(output.data.data() + r * n, output.grad.data() + r * n,
                                       gx + r * n, n);
        }
      },
      x);
  return out;
}

}  // namespace

Tensor softmax(const Tensor& x) {
  return softmax_impl("softmax", x, Tensor());
}

Tensor masked_softmax(const Tensor& x, const Tensor& mask) {
  detail::require_defined("masked_softmax", mask);
  return softmax_impl("masked_softmax", x, mask);
}

}  // namespace nn_core
