#include "nn_core/sgd.hpp"

#include <stdexcept>

#include "op_support.hpp"

namespace nn_core {

SGD::SGD(const std::vector<Tensor>& params, const SGDOptions& options)
    : SGD(std::vector<ParamGroup>{ParamGroup{params, {}, {}}}, options) {}

SGD::SGD(const std::vector<ParamGroup>& groups, const SGDOptions& options)
    : Optimizer(groups, options.lr, options.weight_decay, {"momentum_buffer"}, "SGD"),
      options_(options) {
  if (options.momentum < 0.0 || (options.nesterov && options.momentum <= 0.0)) {
    throw std::invalid_argument("SGD: momentum must be >= 0 (and > 0 for nesterov), got " +
                                std::to_string(options.momentum));
  }
}

void SGD::step() {
  size_t k = 0;
  for (Group& group : groups_) {
    const float lr = static_cast<float>(group.lr);
    const float wd = static_cast<float>(group.weight_decay);
    const float momentum = static_cast<float>(options_.momentum);
    for (Tensor& p : group.params) {
      const size_t index = k++;
      if (!p.has_grad()) continue;
      const int64_t n = p.numel();
      auto param = detail::array(p.data(), n);
      Eigen::ArrayXf d = detail::array(p.grad_data(), n);
      if (wd != 0.0f) d += wd * param;
      if (momentum != 0.0f) {
        ParamState& state = state_for(index, n);
        auto buf = detail::array(state.buffers[0].data(), n);
        buf = state.step == 0 ? d : (momentum * buf + d).eval();
        d = options_.nesterov ? (d + momentum * buf).eval() : Eigen::ArrayXf(buf);
        ++state.step;
      }
      param -= lr * d;
    }
  }
}

}  // namespace nn_core
