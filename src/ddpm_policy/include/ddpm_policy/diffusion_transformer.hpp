#pragma once
// The noise model: Diffusion Policy's TransformerForDiffusion in its low-dim, obs-as-condition,
// causal layout (diffusion_policy/model/diffusion/transformer_for_diffusion.py at 5ba07ac).
//
//   memory = encoder( [sinusoid(t), cond_obs_emb(obs_0..obs_{To-1})] + cond_pos_emb )
//   x      = input_emb(noisy actions) + pos_emb
//   x      = n_layer x pre-norm decoder layer(x, memory; causal self-attention,
//                                             cross-attention mask i >= s - 1)
//   eps    = head( ln_f(x) )
#include <memory>
#include <vector>

#include "ddpm_policy/config.hpp"
#include "ddpm_policy/matrix.hpp"
#include "ddpm_policy/sampler.hpp"
#include "nn_core/nn_core.hpp"

namespace ddpm_policy {

class DiffusionTransformer : public nn_core::Module {
 public:
  /// Builds the layers the config describes (obs_dim, action_dim, obs_steps, horizon, n_layer,
  /// n_head, n_emb, dropouts) and initialises them as DP's _init_weights: Linear and attention
  /// weights and both position embeddings N(0, 0.02), biases 0, LayerNorm (1, 0).
  DiffusionTransformer(const Config& config, nn_core::Generator& generator);

  /// noisy_actions (B, Tp, Da), timesteps B integers in [0, K), cond (B, To, Do) normalised
  /// observations -> predicted noise (B, Tp, Da).
  nn_core::Tensor forward(const nn_core::Tensor& noisy_actions, const std::vector<int>& timesteps,
                          const nn_core::Tensor& cond);

  /// DP's get_optim_groups: group 0 = every Linear and attention weight matrix with
  /// `weight_decay`, group 1 = biases, LayerNorm parameters and position embeddings without.
  std::vector<nn_core::ParamGroup> optim_groups(double weight_decay) const;

  const Config& config() const { return config_; }

 private:
  Config config_;
  std::shared_ptr<nn_core::Linear> input_emb_;
  nn_core::Tensor pos_emb_;  // (1, Tp, E)
  std::shared_ptr<nn_core::Linear> cond_obs_emb_;
  nn_core::Tensor cond_pos_emb_;  // (1, 1 + To, E)
  std::shared_ptr<nn_core::Sequential> encoder_;
  std::shared_ptr<nn_core::TransformerDecoder> decoder_;
  std::shared_ptr<nn_core::LayerNorm> ln_f_;
  std::shared_ptr<nn_core::Linear> head_;
  std::shared_ptr<nn_core::Dropout> drop_;
  nn_core::Tensor self_attn_mask_;    // (Tp, Tp), 1 = blocked (causal)
  nn_core::Tensor memory_attn_mask_;  // (Tp, 1 + To), 1 = blocked
};

/// The model as a NoisePredictor for the samplers: runs it without a tape, in eval mode.
class TransformerNoisePredictor : public NoisePredictor {
 public:
  explicit TransformerNoisePredictor(std::shared_ptr<DiffusionTransformer> model);
  RowMatrix predict_noise(const RowMatrix& noisy_actions, int timestep,
                          const RowMatrix& cond) override;

 private:
  std::shared_ptr<DiffusionTransformer> model_;
};

}  // namespace ddpm_policy
