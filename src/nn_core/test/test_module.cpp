#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gradcheck.hpp"
#include "nn_core/nn_core.hpp"

using nn_core::Generator;
using nn_core::Shape;
using nn_core::Tensor;
using nn_core::testing::gradcheck;
using nn_core::testing::random_input;

TEST(Linear, InitialisesWithinTorchBoundsAndNamesItsParameters) {
  Generator g(1);
  nn_core::Linear layer(16, 4, g);
  EXPECT_EQ(layer.weight.shape(), (Shape{4, 16}));
  EXPECT_EQ(layer.bias.shape(), (Shape{4}));
  for (float v : layer.weight.to_vector()) EXPECT_LE(std::abs(v), 0.25f);
  const auto named = layer.named_parameters();
  ASSERT_EQ(named.size(), 2u);
  EXPECT_EQ(named[0].first, "weight");
  EXPECT_EQ(named[1].first, "bias");
  EXPECT_TRUE(layer.weight.requires_grad());
  nn_core::Linear no_bias(3, 2, g, false);
  EXPECT_FALSE(no_bias.bias.defined());
  EXPECT_EQ(no_bias.parameters().size(), 1u);
  EXPECT_THROW(nn_core::Linear(0, 2, g), std::invalid_argument);
}

TEST(Linear, ModuleGradientsMatchFiniteDifferences) {
  Generator g(2);
  nn_core::Linear layer(5, 3, g);
  const Tensor x = random_input(Shape{4, 5}, g);
  EXPECT_TRUE(gradcheck([&](const auto& in) { return layer.forward(in[0]); },
                        {x, layer.weight, layer.bias}));
}

TEST(Sequential, MlpNamesParametersLikeTorchSequential) {
  Generator g(3);
  auto mlp = nn_core::make_mlp({25, {64, 64}, 7, nn_core::Activation::kTanh}, g);
  std::vector<std::string> names;
  for (const auto& [name, tensor] : mlp->named_parameters()) names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{"0.weight", "0.bias", "2.weight", "2.bias", "4.weight",
                                             "4.bias"}));
  EXPECT_EQ(mlp->size(), 5u);
  EXPECT_NE(std::dynamic_pointer_cast<nn_core::Tanh>((*mlp)[1]), nullptr);
  EXPECT_EQ(mlp->forward(Tensor::zeros(Shape{3, 25})).shape(), (Shape{3, 7}));
  EXPECT_THROW(nn_core::make_mlp({25, {0}, 7}, g), std::invalid_argument);
}

TEST(Sequential, MlpGradientsMatchFiniteDifferencesForEveryActivation) {
  for (auto act :
       {nn_core::Activation::kTanh, nn_core::Activation::kReLU, nn_core::Activation::kGELU,
        nn_core::Activation::kMish, nn_core::Activation::kSiLU, nn_core::Activation::kSigmoid}) {
    Generator g(4);
    auto mlp = nn_core::make_mlp({3, {5, 4}, 2, act}, g);
    std::vector<Tensor> inputs = {random_input(Shape{3, 3}, g)};
    for (const Tensor& p : mlp->parameters()) inputs.push_back(p);
    EXPECT_TRUE(gradcheck([&](const auto& in) { return mlp->forward(in[0]); }, inputs))
        << static_cast<int>(act);
  }
}

TEST(Module, LoadStateDictCopiesValuesAndRejectsMismatchesWithoutChanges) {
  Generator g(5);
  auto a = nn_core::make_mlp({4, {3}, 2}, g);
  auto b = nn_core::make_mlp({4, {3}, 2}, g);
  b->load_state_dict(a->state_dict());
  EXPECT_EQ(a->parameters()[0].to_vector(), b->parameters()[0].to_vector());

  auto other = nn_core::make_mlp({4, {5}, 2}, g);
  const std::vector<float> before = b->parameters()[0].to_vector();
  EXPECT_THAT([&] { b->load_state_dict(other->state_dict()); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("'0.weight': expected shape [3, 4], got [5, 4]")));
  EXPECT_EQ(b->parameters()[0].to_vector(), before);

  nn_core::StateDict partial = a->state_dict();
  partial.erase("2.bias");
  partial.emplace("extra", Tensor::zeros(Shape{1}));
  EXPECT_THAT([&] { b->load_state_dict(partial); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::AllOf(::testing::HasSubstr("missing key '2.bias'"),
                                   ::testing::HasSubstr("unexpected key 'extra'"))));
}

TEST(Module, TrainAndEvalReachChildrenAndZeroGradClearsAll) {
  Generator g(6);
  auto mlp = nn_core::make_mlp({2, {2}, 1}, g);
  mlp->eval();
  EXPECT_FALSE((*mlp)[0]->is_training());
  mlp->train();
  EXPECT_TRUE((*mlp)[2]->is_training());
  nn_core::sum(mlp->forward(Tensor::ones(Shape{1, 2}))).backward();
  EXPECT_TRUE(mlp->parameters()[0].has_grad());
  mlp->zero_grad();
  for (const Tensor& p : mlp->parameters()) EXPECT_FALSE(p.has_grad());
}
