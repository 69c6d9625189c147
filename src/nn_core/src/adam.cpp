#include "nn_core/adam.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "op_support.hpp"

namespace nn_core {

namespace {
std::vector<ParamGroup> one_group(const std::vector<Tensor>& params) {
  return {ParamGroup{params, {}, {}}};
}
AdamOptions as_adam(const AdamWOptions& o) {
  return AdamOptions{o.lr, o.beta1, o.beta2, o.eps, o.weight_decay};
}
}  // namespace

Adam::Adam(const std::vector<Tensor>& params, const AdamOptions& options)
    : Adam(one_group(params), options, false, "Adam") {}

Adam::Adam(const std::vector<ParamGroup>& groups, const AdamOptions& options)
    : Adam(groups, options, false, "Adam") {}

Adam::Adam(const std::vector<ParamGroup>& groups, const AdamOptions& options, bool decoupled,
           const char* name)
    : Optimizer(groups, options.lr, options.weight_decay, {"exp_avg", "exp_avg_sq"}, name),
      options_(options),
      decoupled_(decoupled) {
  if (!(options.beta1 >= 0.0 && options.beta1 < 1.0) ||
      !(options.beta2 >= 0.0 && options.beta2 < 1.0) || !(options.eps >= 0.0)) {
    throw std::invalid_argument(
        std::string(name) + ": betas must lie in [0, 1) and eps be >= 0, got beta1 " +
        std::to_string(options.beta1) + ", beta2 " + std::to_string(options.beta2) + ", eps " +
        std::to_string(options.eps));
  }
}

void Adam::step() {
  const float beta1 = static_cast<float>(options_.beta1);
  const float beta2 = static_cast<float>(options_.beta2);
  size_t k = 0;
  for (Group& group : groups_) {
    for (Tensor& p : group.params) {
      const size_t index = k++;
      if (!p.has_grad()) continue;
      const int64_t n = p.numel();
      ParamState& state = state_for(index, n);
      ++state.step;
      auto param = detail::array(p.data(), n);
      auto grad = detail::array(p.grad_data(), n);
      auto m = detail::array(state.buffers[0].data(), n);
      auto v = detail::array(state.buffers[1].data(), n);
      const float wd = static_cast<float>(group.weight_decay);
      const float lr = static_cast<float>(group.lr);
      // As torch.optim.Adam (single-tensor path): step_size = lr / bc1,
      // denom = sqrt(v) / sqrt(bc2) + eps.
      const double bc1 = 1.0 - std::pow(options_.beta1, static_cast<double>(state.step));
      const double bc2 = 1.0 - std::pow(options_.beta2, static_cast<double>(state.step));
      const float step_size = static_cast<float>(group.lr / bc1);
      const float inv_sqrt_bc2 = static_cast<float>(1.0 / std::sqrt(bc2));
      const float eps = static_cast<float>(options_.eps);
      if (decoupled_) {
        if (wd != 0.0f) param *= 1.0f - lr * wd;
        m = beta1 * m + (1.0f - beta1) * grad;
        v = beta2 * v + (1.0f - beta2) * grad.square();
      } else if (wd != 0.0f) {
        const Eigen::ArrayXf g = grad + wd * param;
        m = beta1 * m + (1.0f - beta1) * g;
        v = beta2 * v + (1.0f - beta2) * g.square();
      } else {
        m = beta1 * m + (1.0f - beta1) * grad;
        v = beta2 * v + (1.0f - beta2) * grad.square();
      }
      param -= step_size * m / (v.sqrt() * inv_sqrt_bc2 + eps);
    }
  }
}

AdamW::AdamW(const std::vector<Tensor>& params, const AdamWOptions& options)
    : Adam(one_group(params), as_adam(options), true, "AdamW") {}

AdamW::AdamW(const std::vector<ParamGroup>& groups, const AdamWOptions& options)
    : Adam(groups, as_adam(options), true, "AdamW") {}

}  // namespace nn_core
