#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "gradcheck.hpp"
#include "nn_core/nn_core.hpp"

using nn_core::Generator;
using nn_core::Shape;
using nn_core::Tensor;
using nn_core::testing::gradcheck;
using nn_core::testing::random_input;

namespace {
std::vector<std::string> names_of(const nn_core::Module& m) {
  std::vector<std::string> names;
  for (const auto& [name, tensor] : m.named_parameters()) names.push_back(name);
  return names;
}
}  // namespace

TEST(MultiheadAttention, NamesParametersLikeTorchAndStartsWithZeroBiases) {
  Generator g(1);
  nn_core::MultiheadAttention mha(8, 2, g);
  EXPECT_EQ(names_of(mha), (std::vector<std::string>{"in_proj_weight", "in_proj_bias",
                                                     "out_proj.weight", "out_proj.bias"}));
  EXPECT_EQ(mha.in_proj_weight.shape(), (Shape{24, 8}));
  EXPECT_EQ(nn_core::sum(nn_core::abs(mha.in_proj_bias)).item(), 0.0f);
  EXPECT_EQ(nn_core::sum(nn_core::abs(mha.out_proj->bias)).item(), 0.0f);
  EXPECT_THROW(nn_core::MultiheadAttention(8, 3, g), std::invalid_argument);
}

TEST(MultiheadAttention, SelfAttentionFastPathEqualsSeparateProjections) {
  Generator g(2);
  nn_core::MultiheadAttention mha(8, 4, g);
  nn_core::init::normal_(mha.in_proj_bias, 0.0f, 0.5f, g);
  const Tensor x = Tensor::randn(Shape{2, 5, 8}, g);
  const Tensor mask = nn_core::causal_mask(5);
  const Tensor fused = mha.forward(x, x, x, mask);
  const Tensor separate = mha.forward(x, x.detach(), x.detach(), mask);
  for (int64_t i = 0; i < fused.numel(); ++i)
    EXPECT_NEAR(fused.data()[i], separate.data()[i], 1e-5);
}

TEST(MultiheadAttention, GradientsMatchFiniteDifferencesForSelfAndCrossAttention) {
  Generator g(3);
  nn_core::MultiheadAttention mha(4, 2, g);
  nn_core::init::normal_(mha.in_proj_bias, 0.0f, 0.5f, g);
  const Tensor x = random_input(Shape{2, 3, 4}, g);
  const Tensor memory = random_input(Shape{2, 2, 4}, g);
  std::vector<Tensor> inputs = {x, memory};
  for (const Tensor& p : mha.parameters()) inputs.push_back(p);
  EXPECT_TRUE(gradcheck(
      [&](const auto& in) { return mha.forward(in[0], in[0], in[0], nn_core::causal_mask(3)); },
      inputs));
  EXPECT_TRUE(gradcheck([&](const auto& in) { return mha.forward(in[0], in[1], in[1]); }, inputs));
}

TEST(TransformerDecoderLayer, NamesMatchTorchAndStackPrefixesLayers) {
  Generator g(4);
  nn_core::TransformerDecoder decoder({8, 2, 0, 0.0f, 0}, 2, g);
  const auto names = names_of(decoder);
  for (const char* expected :
       {"layers.0.self_attn.in_proj_weight", "layers.0.multihead_attn.out_proj.bias",
        "layers.1.linear1.weight", "layers.1.linear2.bias", "layers.1.norm3.weight"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  }
  EXPECT_EQ(decoder.layers[0]->linear1->out_features(), 32);  // 4 * d_model by default
  EXPECT_EQ(names.size(), 2u * 18u);  // torch: 18 parameter tensors per layer
}

TEST(TransformerDecoderLayer, GradientsMatchFiniteDifferences) {
  Generator g(5);
  nn_core::TransformerDecoderLayer layer({4, 2, 8, 0.0f, 0}, g);
  const Tensor tgt = random_input(Shape{2, 3, 4}, g);
  const Tensor memory = random_input(Shape{2, 2, 4}, g);
  Tensor memory_mask = Tensor::zeros(Shape{3, 2});
  memory_mask.data()[1] = 1.0f;  // Diffusion Policy style: token 0 sees memory 0 only
  std::vector<Tensor> inputs = {tgt, memory};
  for (const Tensor& p : layer.parameters()) inputs.push_back(p);
  EXPECT_TRUE(gradcheck(
      [&](const auto& in) {
        return layer.forward(in[0], in[1], nn_core::causal_mask(3), memory_mask);
      },
      inputs));
}

TEST(TransformerDecoderLayer, DropoutIsActiveInTrainingAndOffInEval) {
  Generator g(6);
  nn_core::TransformerDecoder decoder({8, 2, 0, 0.5f, 3}, 1, g);
  const Tensor tgt = Tensor::randn(Shape{1, 4, 8}, g);
  const Tensor memory = Tensor::randn(Shape{1, 2, 8}, g);
  decoder.eval();
  const Tensor a = decoder.forward(tgt, memory);
  const Tensor b = decoder.forward(tgt, memory);
  EXPECT_EQ(a.to_vector(), b.to_vector());
  decoder.train();
  EXPECT_NE(decoder.forward(tgt, memory).to_vector(), a.to_vector());
}

TEST(TransformerDecoderLayer, ExtraStateRestoresEveryDropoutGeneratorExactly) {
  Generator g(6);
  nn_core::TransformerDecoder a({8, 2, 16, 0.3f, 40}, 2, g);
  const nn_core::Metadata initial = a.extra_state();
  // Per layer: the two attentions' generators and the four Dropout modules'.
  EXPECT_EQ(initial.size(), 2u * 6u);
  EXPECT_EQ(initial.count("layers.1.self_attn.dropout_generator"), 1u);
  EXPECT_EQ(initial.count("layers.0.dropout3.generator"), 1u);

  const Tensor x = random_input(Shape{2, 3, 8}, g);
  const Tensor memory = random_input(Shape{2, 2, 8}, g);
  a.forward(x, memory);  // advances every generator
  const nn_core::Metadata saved = a.extra_state();
  EXPECT_NE(saved, initial);
  const std::vector<float> next = a.forward(x, memory).to_vector();

  Generator other(7);
  nn_core::TransformerDecoder b({8, 2, 16, 0.3f, 40}, 2, other);
  b.load_state_dict(a.state_dict());
  b.load_extra_state(saved);
  EXPECT_EQ(b.forward(x, memory).to_vector(), next);
  EXPECT_EQ(b.extra_state(), a.extra_state());
}

TEST(TransformerDecoderLayer, LoadExtraStateRejectsMismatchesWithoutChanges) {
  Generator g(8);
  nn_core::TransformerDecoderLayer layer({4, 2, 8, 0.1f, 0}, g);
  const nn_core::Metadata before = layer.extra_state();
  nn_core::Metadata bad = before;
  bad.erase("dropout1.generator");
  bad["dropout9.generator"] = before.at("dropout.generator");
  bad["dropout2.generator"] = "not a state";
  try {
    layer.load_extra_state(bad);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_THAT(error.what(), testing::HasSubstr("missing key 'dropout1.generator'"));
    EXPECT_THAT(error.what(), testing::HasSubstr("unexpected key 'dropout9.generator'"));
    EXPECT_THAT(error.what(), testing::HasSubstr("'dropout2.generator': Generator::set_state"));
  }
  EXPECT_EQ(layer.extra_state(), before);
}
