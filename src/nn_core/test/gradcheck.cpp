#include "gradcheck.hpp"

#include <cmath>
#include <sstream>

#include "nn_core/nn_core.hpp"

namespace nn_core::testing {

namespace {
double weighted_sum(const Tensor& out, const Tensor& weights) {
  double total = 0.0;
  for (int64_t i = 0; i < out.numel(); ++i) {
    total += static_cast<double>(out.data()[i]) * weights.data()[i];
  }
  return total;
}
}  // namespace

::testing::AssertionResult gradcheck(const std::function<Tensor(const std::vector<Tensor>&)>& f,
                                     const std::vector<Tensor>& inputs,
                                     const GradcheckOptions& options) {
  for (const Tensor& input : inputs) {
    Tensor handle = input;
    handle.zero_grad();
  }
  const Tensor out = f(inputs);
  Generator generator(options.seed);
  const Tensor weights = Tensor::randn(out.shape(), generator);
  sum(mul(out, weights)).backward();

  std::ostringstream failures;
  int failed = 0;
  for (size_t i = 0; i < inputs.size(); ++i) {
    if (!inputs[i].requires_grad()) continue;
    Tensor input = inputs[i];
    const Tensor analytic = input.grad();
    for (int64_t j = 0; j < input.numel(); ++j) {
      const float original = input.data()[j];
      double losses[2];
      for (int side = 0; side < 2; ++side) {
        input.data()[j] = original + static_cast<float>(side == 0 ? options.eps : -options.eps);
        NoGradGuard no_grad;
        losses[side] = weighted_sum(f(inputs), weights);
      }
      input.data()[j] = original;
      // The float perturbation actually applied, not the nominal one.
      const double step = static_cast<double>(original + static_cast<float>(options.eps)) -
                          static_cast<double>(original - static_cast<float>(options.eps));
      const double numeric = (losses[0] - losses[1]) / step;
      const double got = analytic.defined() ? analytic.data()[j] : 0.0;
      if (std::abs(got - numeric) > options.atol + options.rtol * std::abs(numeric)) {
        if (++failed <= 8) {
          failures << "\n  input " << i << " " << input.shape().str() << " element " << j
                   << ": analytic " << got << ", numeric " << numeric;
        }
      }
    }
  }
  if (failed > 0) {
    return ::testing::AssertionFailure() << failed << " gradient entries differ" << failures.str();
  }
  return ::testing::AssertionSuccess();
}

Tensor random_input(const Shape& shape, Generator& generator, float scale) {
  Tensor t = Tensor::randn(shape, generator);
  for (int64_t i = 0; i < t.numel(); ++i) t.data()[i] *= scale;
  return t.set_requires_grad(true);
}

Tensor random_input_away_from(const Shape& shape, Generator& generator,
                              const std::vector<float>& kinks, float margin) {
  Tensor t = Tensor::randn(shape, generator);
  for (int64_t i = 0; i < t.numel(); ++i) {
    for (float kink : kinks) {
      float& v = t.data()[i];
      if (std::abs(v - kink) < margin) v = kink + (v < kink ? -2.0f : 2.0f) * margin;
    }
  }
  return t.set_requires_grad(true);
}

}  // namespace nn_core::testing
