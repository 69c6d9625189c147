#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "nn_core/nn_core.hpp"

using nn_core::Shape;
using nn_core::Tensor;

namespace {
Tensor parameter(float value) {
  return Tensor::full(Shape{1}, value).set_requires_grad(true);
}

/// Gives `p` the gradient `g` through a backward pass of g * p.
void set_grad(Tensor& p, float g) {
  p.zero_grad();
  nn_core::sum(p * g).backward();
}

/// One step of torch.optim.Adam's update rule in double precision.
struct AdamReference {
  double p, m = 0, v = 0;
  int t = 0;
  void step(double g, double lr, double b1, double b2, double eps, double wd, bool decoupled) {
    ++t;
    if (decoupled) {
      p *= 1 - lr * wd;
    } else {
      g += wd * p;
    }
    m = b1 * m + (1 - b1) * g;
    v = b2 * v + (1 - b2) * g * g;
    const double bc1 = 1 - std::pow(b1, t), bc2 = 1 - std::pow(b2, t);
    p -= lr / bc1 * m / (std::sqrt(v) / std::sqrt(bc2) + eps);
  }
};
}  // namespace

TEST(SGD, PlainAndMomentumStepsMatchHandComputedValues) {
  Tensor p = parameter(1.0f);
  nn_core::SGD plain({p}, {0.1});
  set_grad(p, 0.5f);
  plain.step();
  EXPECT_FLOAT_EQ(p.item(), 0.95f);

  Tensor q = parameter(1.0f);
  nn_core::SGD momentum({q}, {0.1, 0.9});
  set_grad(q, 0.5f);
  momentum.step();  // buffer = 0.5
  EXPECT_FLOAT_EQ(q.item(), 0.95f);
  set_grad(q, 0.5f);
  momentum.step();  // buffer = 0.9 * 0.5 + 0.5 = 0.95
  EXPECT_FLOAT_EQ(q.item(), 0.855f);
}

TEST(SGD, SkipsParametersWithoutGradientAndRejectsBadMomentum) {
  Tensor p = parameter(2.0f);
  nn_core::SGD sgd({p}, {0.1});
  sgd.step();
  EXPECT_FLOAT_EQ(p.item(), 2.0f);
  EXPECT_THROW(nn_core::SGD({p}, {0.1, -1.0}), std::invalid_argument);
}

TEST(Adam, StepsMatchTheTorchUpdateRule) {
  const nn_core::AdamOptions options{0.1, 0.9, 0.999, 1e-5, 0.0};
  Tensor p = parameter(1.0f);
  nn_core::Adam adam({p}, options);
  AdamReference reference{1.0};
  for (float g : {0.5f, -0.25f, 1.0f, 0.125f}) {
    set_grad(p, g);
    adam.step();
    reference.step(g, 0.1, 0.9, 0.999, 1e-5, 0.0, false);
    EXPECT_NEAR(p.item(), reference.p, 5e-6);  // float32 moments vs double reference
  }
  // First step of Adam moves by lr * g / (|g| + eps), i.e. about lr.
  Tensor q = parameter(1.0f);
  nn_core::Adam first({q}, options);
  set_grad(q, 0.5f);
  first.step();
  EXPECT_NEAR(q.item(), 0.9f, 1e-5);
}

TEST(Adam, L2WeightDecayIsAddedToTheGradient) {
  Tensor p = parameter(2.0f);
  nn_core::Adam adam({p}, {0.01, 0.9, 0.999, 1e-8, 0.5});
  AdamReference reference{2.0};
  for (float g : {0.3f, 0.1f}) {
    set_grad(p, g);
    adam.step();
    reference.step(g, 0.01, 0.9, 0.999, 1e-8, 0.5, false);
    EXPECT_NEAR(p.item(), reference.p, 5e-6);
  }
}

TEST(AdamW, DecoupledDecayAppliesOnlyToGroupsThatAskForIt) {
  Tensor w = parameter(1.0f);
  Tensor b = parameter(1.0f);
  nn_core::AdamW adamw({nn_core::ParamGroup{{w}, {}, {}}, nn_core::ParamGroup{{b}, {}, 0.0}},
                       {0.1, 0.9, 0.95, 1e-8, 0.1});
  EXPECT_DOUBLE_EQ(adamw.weight_decay(0), 0.1);
  EXPECT_DOUBLE_EQ(adamw.weight_decay(1), 0.0);
  set_grad(w, 0.5f);
  set_grad(b, 0.5f);
  adamw.step();
  EXPECT_NEAR(w.item(), 1.0 * (1 - 0.1 * 0.1) - 0.1, 1e-6);  // 0.89
  EXPECT_NEAR(b.item(), 0.9, 1e-6);
  AdamReference reference{0.89};
  reference.m = 0.05;
  reference.v = 0.05 * 0.25;
  reference.t = 1;
  set_grad(w, -1.0f);
  adamw.step();
  reference.step(-1.0, 0.1, 0.9, 0.95, 1e-8, 0.1, true);
  EXPECT_NEAR(w.item(), reference.p, 5e-6);
}

TEST(Optimizer, GroupLearningRatesCanBeReadAndSet) {
  Tensor a = parameter(0.0f);
  Tensor b = parameter(0.0f);
  nn_core::Adam adam({nn_core::ParamGroup{{a}, 0.5, {}}, nn_core::ParamGroup{{b}, {}, {}}}, {0.01});
  EXPECT_DOUBLE_EQ(adam.lr(0), 0.5);
  EXPECT_DOUBLE_EQ(adam.lr(1), 0.01);
  adam.set_lr(0.2);
  EXPECT_DOUBLE_EQ(adam.lr(1), 0.2);
  EXPECT_DOUBLE_EQ(adam.initial_lr(0), 0.5);
  EXPECT_THROW(nn_core::Adam({nn_core::ParamGroup{{a}, -1.0, {}}}, {}), std::invalid_argument);
  EXPECT_THROW(nn_core::Adam({a}, {0.1, 1.0}), std::invalid_argument);
}

TEST(Optimizer, StateSavedToSafetensorsResumesIdentically) {
  nn_core::Generator g(5);
  auto net_a = nn_core::make_mlp({3, {4}, 2}, g);
  auto net_b = nn_core::make_mlp({3, {4}, 2}, g);
  net_b->load_state_dict(net_a->state_dict());
  nn_core::Adam opt_a(net_a->parameters(), {0.05, 0.9, 0.999, 1e-5});
  const Tensor x = Tensor::randn(Shape{5, 3}, g);
  auto train_step = [&](nn_core::Sequential& net, nn_core::Optimizer& opt) {
    opt.zero_grad();
    nn_core::mean(nn_core::square(net.forward(x))).backward();
    opt.step();
  };
  for (int i = 0; i < 3; ++i) train_step(*net_a, opt_a);
  const std::string path = ::testing::TempDir() + "/nn_core_adam_state.safetensors";
  nn_core::save_safetensors(path, opt_a.state_dict());
  net_b->load_state_dict(net_a->state_dict());
  nn_core::Adam opt_b(net_b->parameters(), {0.05, 0.9, 0.999, 1e-5});
  opt_b.load_state_dict(nn_core::load_safetensors(path));
  train_step(*net_a, opt_a);
  train_step(*net_b, opt_b);
  for (size_t i = 0; i < net_a->parameters().size(); ++i) {
    EXPECT_EQ(net_a->parameters()[i].to_vector(), net_b->parameters()[i].to_vector());
  }
  std::remove(path.c_str());
}

TEST(Optimizer, LoadStateDictRejectsAnotherOptimiserOrShape) {
  Tensor a = parameter(1.0f);
  nn_core::Adam adam({a}, {});
  set_grad(a, 1.0f);
  adam.step();
  nn_core::SGD sgd({a}, {0.1});
  EXPECT_THAT([&] { sgd.load_state_dict(adam.state_dict()); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("expected 'SGD', got 'Adam'")));
  Tensor wide = Tensor::zeros(Shape{2}).set_requires_grad(true);
  nn_core::Adam other({wide}, {});
  EXPECT_THAT([&] { other.load_state_dict(adam.state_dict()); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("expected shape [2], got [1]")));
}
