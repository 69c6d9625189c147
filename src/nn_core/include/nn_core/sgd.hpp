#pragma once
// Stochastic gradient descent with optional momentum and L2 weight decay (torch::optim::SGD).

#include "nn_core/optimizer.hpp"

namespace nn_core {

struct SGDOptions {
  double lr = 1e-2;
  double momentum = 0.0;
  double weight_decay = 0.0;  // L2: added to the gradient
  bool nesterov = false;
};

class SGD : public Optimizer {
 public:
  SGD(const std::vector<Tensor>& params, const SGDOptions& options);
  SGD(const std::vector<ParamGroup>& groups, const SGDOptions& options);
  void step() override;

 private:
  SGDOptions options_;
};

}  // namespace nn_core
