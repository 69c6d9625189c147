#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ddpm_policy/diffusion_transformer.hpp"

namespace ddpm_policy {
namespace {

using testing::HasSubstr;
using testing::ThrowsMessage;

Config model_config(int obs_dim, int action_dim, int n_emb, int n_layer) {
  Config config;
  config.obs_dim = obs_dim;
  config.action_dim = action_dim;
  config.n_emb = n_emb;
  config.n_layer = n_layer;
  config.p_drop_attn = 0.0f;
  return config;
}

int64_t parameter_count(const nn_core::Module& module) {
  int64_t count = 0;
  for (const nn_core::Tensor& p : module.parameters()) count += p.numel();
  return count;
}

TEST(DiffusionTransformer, ParameterCountsMatchTheReference) {
  nn_core::Generator generator(0);
  Config push_t = model_config(20, 2, 256, 8);  // DP PushT low-dim: 8,965,122 parameters
  EXPECT_EQ(parameter_count(DiffusionTransformer(push_t, generator)), 8965122);
  Config cpu = model_config(25, 7, 128, 4);  // torch_dit_bench.py CPU-sized: 1,197,959
  EXPECT_EQ(parameter_count(DiffusionTransformer(cpu, generator)), 1197959);
}

TEST(DiffusionTransformer, ParametersHaveDiffusionPolicysNames) {
  nn_core::Generator generator(0);
  const DiffusionTransformer model(model_config(3, 2, 16, 2), generator);
  const nn_core::StateDict state = model.state_dict();
  for (const char* name : {"input_emb.weight", "pos_emb", "cond_obs_emb.weight", "cond_pos_emb",
                           "encoder.0.weight", "encoder.2.bias", "ln_f.weight", "head.weight"}) {
    EXPECT_EQ(state.count(name), 1u) << name;
  }
  EXPECT_EQ(state.at("pos_emb").shape(), nn_core::Shape({1, 16, 16}));
  EXPECT_EQ(state.at("cond_pos_emb").shape(), nn_core::Shape({1, 3, 16}));
}

TEST(DiffusionTransformer, InitialisesLikeDiffusionPolicy) {
  nn_core::Generator generator(4);
  const DiffusionTransformer model(model_config(25, 7, 128, 2), generator);
  for (const auto& [name, parameter] : model.named_parameters()) {
    const std::vector<float> values = parameter.to_vector();
    const Eigen::Map<const Eigen::ArrayXf> v(values.data(),
                                             static_cast<Eigen::Index>(values.size()));
    if (parameter.dim() >= 2) {
      const double std = std::sqrt((v - v.mean()).square().mean());
      EXPECT_NEAR(std, 0.02, 0.002) << name;
    } else if (name.size() >= 4 && name.compare(name.size() - 4, 4, "bias") == 0) {
      EXPECT_EQ(v.abs().maxCoeff(), 0.0f) << name;
    } else {
      EXPECT_TRUE((v == 1.0f).all()) << name;  // LayerNorm weights
    }
  }
}

TEST(DiffusionTransformer, OptimiserGroupsDecayOnlyWeightMatrices) {
  nn_core::Generator generator(0);
  const DiffusionTransformer model(model_config(3, 2, 16, 2), generator);
  const std::vector<nn_core::ParamGroup> groups = model.optim_groups(1e-3);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(*groups[0].weight_decay, 1e-3);
  EXPECT_EQ(*groups[1].weight_decay, 0.0);
  for (const nn_core::Tensor& p : groups[0].params) EXPECT_EQ(p.dim(), 2);
  for (const nn_core::Tensor& p : groups[1].params) EXPECT_NE(p.dim(), 2);
  // 2 x (in_proj, out_proj) + 2 FFN per layer, plus input_emb, cond_obs_emb, 2 encoder, head.
  EXPECT_EQ(groups[0].params.size(), 2u * 6u + 5u);
  EXPECT_EQ(groups[0].params.size() + groups[1].params.size(), model.parameters().size());
}

/// Output of the model as a flat vector for one forward pass.
std::vector<float> run(DiffusionTransformer& model, const RowMatrix& actions, int t,
                       const RowMatrix& cond) {
  const Config& c = model.config();
  const nn_core::NoGradGuard no_grad;
  return model
      .forward(
          nn_core::Tensor::from_vector(
              nn_core::Shape({1, c.horizon, c.action_dim}),
              std::vector<float>(actions.data(), actions.data() + actions.size())),
          {t},
          nn_core::Tensor::from_vector(nn_core::Shape({1, c.obs_steps, c.obs_dim}),
                                       std::vector<float>(cond.data(), cond.data() + cond.size())))
      .to_vector();
}

TEST(DiffusionTransformer, MasksAreCausalInActionsAndObservationSteps) {
  nn_core::Generator generator(5);
  Config config = model_config(3, 2, 16, 2);
  config.obs_steps = 3;
  config.horizon = 6;
  config.action_steps = 2;
  DiffusionTransformer model(config, generator);
  model.eval();
  Rng rng(8);
  const RowMatrix actions = standard_normal(6, 2, rng);
  const RowMatrix cond = standard_normal(3, 3, rng);
  const std::vector<float> base = run(model, actions, 40, cond);
  // Changing action token 3 affects outputs 3.. only.
  RowMatrix changed_actions = actions;
  changed_actions(3, 1) += 1.0f;
  const std::vector<float> after_action = run(model, changed_actions, 40, cond);
  // Changing observation step 2 affects action tokens i >= 2 only (mask i >= s - 1, s = 3).
  RowMatrix changed_cond = cond;
  changed_cond(2, 0) += 1.0f;
  const std::vector<float> after_obs = run(model, actions, 40, changed_cond);
  for (int i = 0; i < 6; ++i) {
    for (int d = 0; d < 2; ++d) {
      const float action_effect = std::abs(after_action[i * 2 + d] - base[i * 2 + d]);
      const float obs_effect = std::abs(after_obs[i * 2 + d] - base[i * 2 + d]);
      if (i < 3) EXPECT_EQ(action_effect, 0.0f) << i;
      if (i >= 3) EXPECT_GT(action_effect, 0.0f) << i;
      if (i < 2) EXPECT_EQ(obs_effect, 0.0f) << i;
      if (i >= 2) EXPECT_GT(obs_effect, 0.0f) << i;
    }
  }
  // The diffusion step reaches every token through the always-visible time token.
  const std::vector<float> other_step = run(model, actions, 41, cond);
  EXPECT_NE(other_step[0], base[0]);
}

TEST(DiffusionTransformer, NoisePredictorMatchesForwardOnBatches) {
  nn_core::Generator generator(6);
  auto model = std::make_shared<DiffusionTransformer>(model_config(3, 2, 16, 1), generator);
  Rng rng(9);
  const RowMatrix actions = standard_normal(2 * 16, 2, rng);
  const RowMatrix cond = standard_normal(2 * 2, 3, rng);
  TransformerNoisePredictor predictor(model);
  const RowMatrix eps = predictor.predict_noise(actions, 17, cond);
  ASSERT_EQ(eps.rows(), 32);
  const std::vector<float> second = run(*model, actions.bottomRows(16), 17, cond.bottomRows(2));
  for (int k = 0; k < 32; ++k) EXPECT_NEAR(eps(16 + k / 2, k % 2), second[k], 1e-5f);
}

TEST(DiffusionTransformer, RejectsWrongShapesAndTimesteps) {
  nn_core::Generator generator(0);
  DiffusionTransformer model(model_config(3, 2, 16, 1), generator);
  const nn_core::Tensor actions = nn_core::Tensor::zeros(nn_core::Shape({2, 16, 2}));
  const nn_core::Tensor cond = nn_core::Tensor::zeros(nn_core::Shape({2, 2, 3}));
  EXPECT_THAT(
      [&] {
        model.forward(actions, {0, 1}, nn_core::Tensor::zeros(nn_core::Shape({2, 2, 4})));
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("cond must be (B, 2, 3) (got [2, 2, 4])")));
  EXPECT_THAT([&] { model.forward(actions, {0}, cond); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("batch sizes differ")));
  EXPECT_THAT(
      [&] {
        model.forward(actions, {0, 100}, cond);
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("timestep 100 outside [0, 100)")));
}

}  // namespace
}  // namespace ddpm_policy
