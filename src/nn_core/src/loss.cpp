#include "nn_core/loss.hpp"

#include <stdexcept>

#include "op_support.hpp"

namespace nn_core {

Tensor mse_loss(const Tensor& prediction, const Tensor& target) {
  detail::require_defined("mse_loss", prediction);
  detail::require_defined("mse_loss", target);
  if (prediction.shape() != target.shape()) {
    throw std::invalid_argument("mse_loss: prediction " + prediction.shape().str() +
                                " and target " + target.shape().str() + " differ");
  }
  const int64_t n = prediction.numel();
  Tensor out = detail::empty_like_shape(Shape{});
  out.data()[0] =
      (detail::array(prediction.data(), n) - detail::array(target.data(), n)).square().mean();
  detail::record(
      out,
      [n](TensorImpl& output, const auto& inputs) {
        const float scale = 2.0f * output.grad[0] / static_cast<float>(n);
        const TensorImpl& p = *inputs[0];
        const TensorImpl& t = *inputs[1];
        const auto diff = detail::array(p.data.data(), n) - detail::array(t.data.data(), n);
        if (float* gp = detail::grad_target(*inputs[0])) detail::array(gp, n) += scale * diff;
        if (float* gt = detail::grad_target(*inputs[1])) detail::array(gt, n) -= scale * diff;
      },
      prediction, target);
  return out;
}

}  // namespace nn_core
