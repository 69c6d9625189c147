#pragma once
// Adam (L2 weight decay in the gradient) and AdamW (decoupled weight decay), as torch.optim.

#include "nn_core/optimizer.hpp"

namespace nn_core {

struct AdamOptions {
  double lr = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double eps = 1e-8;
  double weight_decay = 0.0;
};

/// torch.optim.Adam: m and v moments with bias correction; weight_decay adds wd * p to the grad.
class Adam : public Optimizer {
 public:
  Adam(const std::vector<Tensor>& params, const AdamOptions& options);
  Adam(const std::vector<ParamGroup>& groups, const AdamOptions& options);
  void step() override;

 protected:
  Adam(const std::vector<ParamGroup>& groups, const AdamOptions& options, bool decoupled,
       const char* name);

 private:
  AdamOptions options_;
  bool decoupled_;
};

struct AdamWOptions {
  double lr = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double eps = 1e-8;
  double weight_decay = 1e-2;  // torch.optim.AdamW default
};

/// torch.optim.AdamW: p *= 1 - lr * wd before the Adam update.
class AdamW : public Adam {
 public:
  AdamW(const std::vector<Tensor>& params, const AdamWOptions& options);
  AdamW(const std::vector<ParamGroup>& groups, const AdamWOptions& options);
};

}  // namespace nn_core
