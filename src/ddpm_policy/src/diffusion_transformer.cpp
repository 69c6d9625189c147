#include "ddpm_policy/diffusion_transformer.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ddpm_policy {
namespace {

constexpr float kInitStd = 0.02f;  // DP TransformerForDiffusion._init_weights

/// DP's memory mask as nn_core takes it (nonzero = blocked): action token i may see condition
/// token s iff i >= s - 1, i.e. the time token always and observation step k only from i >= k.
nn_core::Tensor memory_mask(int64_t horizon, int64_t cond_tokens) {
  nn_core::Tensor mask = nn_core::Tensor::zeros(nn_core::Shape({horizon, cond_tokens}));
  for (int64_t i = 0; i < horizon; ++i) {
    for (int64_t s = 0; s < cond_tokens; ++s)
      mask.data()[i * cond_tokens + s] = i >= s - 1 ? 0.0f : 1.0f;
  }
  return mask;
}

void require_shape(const nn_core::Tensor& tensor, const char* name, int64_t d1, int64_t d2) {
  if (tensor.dim() != 3 || tensor.size(1) != d1 || tensor.size(2) != d2) {
    throw std::invalid_argument("DiffusionTransformer::forward: " + std::string(name) +
                                " must be (B, " + std::to_string(d1) + ", " + std::to_string(d2) +
                                ") (got " + tensor.shape().str() + ")");
  }
}

}  // namespace

DiffusionTransformer::DiffusionTransformer(const Config& config, nn_core::Generator& generator)
    : config_(config) {
  config_.validate("DiffusionTransformer");
  const int64_t e = config_.n_emb;
  const int64_t cond_tokens = 1 + config_.obs_steps;
  input_emb_ = register_module("input_emb",
                               std::make_shared<nn_core::Linear>(config_.action_dim, e, generator));
  pos_emb_ = register_parameter("pos_emb", nn_core::Tensor::zeros({1, config_.horizon, e}));
  cond_obs_emb_ = register_module("cond_obs_emb",
                                  std::make_shared<nn_core::Linear>(config_.obs_dim, e, generator));
  cond_pos_emb_ = register_parameter("cond_pos_emb", nn_core::Tensor::zeros({1, cond_tokens, e}));
  nn_core::MlpOptions encoder;
  encoder.in_features = e;
  encoder.hidden = {4 * e};
  encoder.out_features = e;
  encoder.activation = nn_core::Activation::kMish;
  encoder_ = register_module("encoder", nn_core::make_mlp(encoder, generator));
  nn_core::TransformerDecoderLayerOptions layer;
  layer.d_model = e;
  layer.nhead = config_.n_head;
  layer.dim_feedforward = 4 * e;
  layer.dropout = config_.p_drop_attn;
  layer.dropout_seed = generator.next_u64();
  decoder_ = register_module(
      "decoder", std::make_shared<nn_core::TransformerDecoder>(layer, config_.n_layer, generator));
  ln_f_ = register_module("ln_f", std::make_shared<nn_core::LayerNorm>(e));
  head_ =
      register_module("head", std::make_shared<nn_core::Linear>(e, config_.action_dim, generator));
  drop_ = register_module(
      "drop", std::make_shared<nn_core::Dropout>(config_.p_drop_emb, generator.next_u64()));

  self_attn_mask_ = nn_core::causal_mask(config_.horizon);
  memory_attn_mask_ = memory_mask(config_.horizon, cond_tokens);

  // Matrices and position embeddings N(0, 0.02), biases 0; LayerNorm weights keep their 1.
  for (auto& [name, parameter] : named_parameters()) {
    if (parameter.dim() >= 2) {
      nn_core::init::normal_(parameter, 0.0f, kInitStd, generator);
    } else if (name.size() >= 4 && name.compare(name.size() - 4, 4, "bias") == 0) {
      nn_core::init::zeros_(parameter);
    }
  }
}

nn_core::Tensor DiffusionTransformer::forward(const nn_core::Tensor& noisy_actions,
                                              const std::vector<int>& timesteps,
                                              const nn_core::Tensor& cond) {
  require_shape(noisy_actions, "noisy_actions", config_.horizon, config_.action_dim);
  require_shape(cond, "cond", config_.obs_steps, config_.obs_dim);
  const int64_t batch = noisy_actions.size(0);
  if (cond.size(0) != batch || static_cast<int64_t>(timesteps.size()) != batch) {
    throw std::invalid_argument("DiffusionTransformer::forward: batch sizes differ: actions " +
                                std::to_string(batch) + ", cond " + std::to_string(cond.size(0)) +
                                ", timesteps " + std::to_string(timesteps.size()));
  }
  for (const int t : timesteps) {
    if (t < 0 || t >= config_.train_timesteps) {
      throw std::invalid_argument("DiffusionTransformer::forward: timestep " + std::to_string(t) +
                                  " outside [0, " + std::to_string(config_.train_timesteps) + ")");
    }
  }
  const nn_core::Tensor time_tokens =
      nn_core::reshape(nn_core::sinusoidal_embedding(
                           std::vector<float>(timesteps.begin(), timesteps.end()), config_.n_emb),
                       {batch, 1, config_.n_emb});
  const nn_core::Tensor cond_tokens = nn_core::cat({time_tokens, cond_obs_emb_->forward(cond)}, 1);
  const nn_core::Tensor memory = encoder_->forward(drop_->forward(cond_tokens + cond_pos_emb_));
  nn_core::Tensor x = drop_->forward(input_emb_->forward(noisy_actions) + pos_emb_);
  x = decoder_->forward(x, memory, self_attn_mask_, memory_attn_mask_);
  return head_->forward(ln_f_->forward(x));
}

std::vector<nn_core::ParamGroup> DiffusionTransformer::optim_groups(double weight_decay) const {
  nn_core::ParamGroup decay;
  decay.weight_decay = weight_decay;
  nn_core::ParamGroup no_decay;
  no_decay.weight_decay = 0.0;
  for (const auto& [name, parameter] : named_parameters()) {
    const bool is_matrix = parameter.dim() == 2;  // Linear and in_proj weights; not LN, not biases
    (is_matrix ? decay : no_decay).params.push_back(parameter);
  }
  return {decay, no_decay};
}

TransformerNoisePredictor::TransformerNoisePredictor(std::shared_ptr<DiffusionTransformer> model)
    : model_(std::move(model)) {
  if (!model_) throw std::invalid_argument("TransformerNoisePredictor: model is null");
}

RowMatrix TransformerNoisePredictor::predict_noise(const RowMatrix& noisy_actions, int timestep,
                                                   const RowMatrix& cond) {
  const Config& config = model_->config();
  const int64_t batch = noisy_actions.rows() / config.horizon;
  const nn_core::NoGradGuard no_grad;
  model_->eval();
  const nn_core::Tensor x = nn_core::Tensor::from_vector(
      nn_core::Shape({batch, config.horizon, config.action_dim}),
      std::vector<float>(noisy_actions.data(), noisy_actions.data() + noisy_actions.size()));
  const nn_core::Tensor c =
      nn_core::Tensor::from_vector(nn_core::Shape({batch, config.obs_steps, config.obs_dim}),
                                   std::vector<float>(cond.data(), cond.data() + cond.size()));
  const nn_core::Tensor eps =
      model_->forward(x, std::vector<int>(static_cast<std::size_t>(batch), timestep), c);
  return Eigen::Map<const RowMatrix>(eps.data(), noisy_actions.rows(), noisy_actions.cols());
}

}  // namespace ddpm_policy
