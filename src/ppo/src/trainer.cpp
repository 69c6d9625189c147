#include "ppo/trainer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nn_core/arithmetic.hpp>
#include <nn_core/autograd.hpp>
#include <nn_core/clip_grad.hpp>
#include <nn_core/distributions.hpp>
#include <nn_core/lr_schedule.hpp>
#include <nn_core/shape_ops.hpp>
#include <numeric>

#include "ppo/gae.hpp"
#include "ppo/ppo_loss.hpp"
#include "ppo/seeding.hpp"

namespace ppo {
namespace {

const Config& validated(const Config& config) {
  config.validate();
  return config;
}

nn_core::AdamOptions adam_options(const Config& config) {
  nn_core::AdamOptions options;
  options.lr = config.learning_rate;
  options.eps = config.adam_epsilon;
  return options;
}

/// 1 - Var(y - y_pred) / Var(y); NaN when Var(y) is 0 (CleanRL's explained_variance).
double explained_variance(const std::vector<float>& y_pred, const std::vector<float>& y) {
  const auto n = static_cast<double>(y.size());
  double mean_y = 0.0, mean_d = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    mean_y += y[i];
    mean_d += y[i] - y_pred[i];
  }
  mean_y /= n;
  mean_d /= n;
  double var_y = 0.0, var_d = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    var_y += (y[i] - mean_y) * (y[i] - mean_y);
    const double d = y[i] - y_pred[i] - mean_d;
    var_d += d * d;
  }
  return var_y == 0.0 ? std::numeric_limits<double>::quiet_NaN() : 1.0 - var_d / var_y;
}

/// Fisher-Yates with the run's generator (std::shuffle's algorithm varies between libraries).
void shuffle(std::vector<std::int64_t>& indices, nn_core::Generator& generator) {
  for (std::size_t i = indices.size(); i > 1; --i)
    std::swap(indices[i - 1], indices[generator.below(i)]);
}

/// Rows `indices[begin, end)` of a (rows x width) array as a (end - begin, width) tensor.
nn_core::Tensor gather_rows(const std::vector<float>& source, std::size_t width,
                            const std::vector<std::int64_t>& indices, std::size_t begin,
                            std::size_t end) {
  nn_core::Tensor out = nn_core::Tensor::empty(
      nn_core::Shape({static_cast<std::int64_t>(end - begin), static_cast<std::int64_t>(width)}));
  float* dst = out.data();
  for (std::size_t k = begin; k < end; ++k, dst += width)
    std::copy_n(source.data() + indices[k] * width, width, dst);
  return out;
}

void gather(const std::vector<float>& source, const std::vector<std::int64_t>& indices,
            std::size_t begin, std::size_t end, std::vector<float>& out) {
  out.resize(end - begin);
  for (std::size_t k = begin; k < end; ++k) out[k - begin] = source[indices[k]];
}

}  // namespace

Diverged::Diverged(std::int64_t iteration_, double loss_, const std::string& what)
    : std::runtime_error(what), iteration(iteration_), loss(loss_) {}

Trainer::Trainer(const Config& config, const EnvFactory& make_env)
    : config_(validated(config)),
      envs_(make_env, static_cast<std::size_t>(config.num_envs),
            stream_seed(config.seed, SeedStream::kEnvs),
            static_cast<std::size_t>(config.num_threads)),
      policy_(config, static_cast<std::int64_t>(envs_.obs_dim()),
              static_cast<std::int64_t>(envs_.act_dim())),
      optimizer_(policy_.network().parameters(), adam_options(config)),
      reward_scaler_(static_cast<std::size_t>(config.num_envs), config.normalize_reward,
                     config.gamma, config.reward_clip),
      buffer_(static_cast<std::size_t>(config.num_steps), static_cast<std::size_t>(config.num_envs),
              envs_.obs_dim(), envs_.act_dim()),
      next_obs_(envs_.num_envs() * envs_.obs_dim()) {}

void Trainer::set_trajectory_hook(TrajectoryHook hook) {
  if (started_)
    throw std::logic_error(
        "Trainer::set_trajectory_hook: set it before train() or load_checkpoint(), so that "
        "every recorded episode is complete");
  envs_.set_trajectory_hook(std::move(hook));
}

void Trainer::set_update_callback(std::function<void(const UpdateStats&)> callback) {
  update_callback_ = std::move(callback);
}

void Trainer::start() {
  envs_.reset();
  policy_.observation_normalizer().update(envs_.observations().data(), envs_.num_envs());
  normalize_current_observations();
  started_ = true;
}

void Trainer::normalize_current_observations() {
  policy_.observation_normalizer().normalize(envs_.observations().data(), envs_.num_envs(),
                                             next_obs_.data());
}

void Trainer::train_until(std::int64_t until_iteration) {
  until_iteration = std::min(until_iteration, config_.num_iterations());
  if (!started_) start();
  session_start_ = std::chrono::steady_clock::now();
  session_steps_ = 0;
  ActorCritic& agent = policy_.network();
  const std::vector<nn_core::Tensor> params = agent.parameters();
  const auto obs_dim = envs_.obs_dim();
  const auto act_dim = envs_.act_dim();
  const auto batch_size = static_cast<std::size_t>(config_.batch_size());
  const auto minibatch_size = static_cast<std::size_t>(config_.minibatch_size());
  const PpoLossOptions loss_options{config_.clip_coef, config_.clip_vloss, config_.ent_coef,
                                    config_.vf_coef, config_.norm_adv};
  const nn_core::LinearDecaySchedule anneal(config_.num_iterations());
  std::vector<std::int64_t> b_inds(batch_size);
  MinibatchTargets mb;

  while (iteration_ < until_iteration) {
    const std::int64_t iteration = iteration_ + 1;
    nn_core::Generator generator(
        mix_seed(stream_seed(config_.seed, SeedStream::kIteration), iteration));
    if (config_.anneal_lr) anneal.apply(optimizer_, iteration - 1);

    // Rollout: num_steps x num_envs transitions with the current policy.
    EpisodeTally tally;
    collect_rollout(generator, tally);
    compute_gae(buffer_, config_.gamma, config_.gae_lambda);

    // Optimise the policy and value networks for update_epochs passes of shuffled minibatches.
    std::iota(b_inds.begin(), b_inds.end(), 0);
    PpoLoss last;
    double clipfrac_sum = 0.0;
    std::int64_t minibatches = 0, epochs_run = 0;
    for (std::int64_t epoch = 0; epoch < config_.update_epochs; ++epoch) {
      shuffle(b_inds, generator);
      for (std::size_t start = 0; start < batch_size; start += minibatch_size) {
        const std::size_t end = start + minibatch_size;
        const nn_core::Tensor mb_obs =
            gather_rows(buffer_.observations, obs_dim, b_inds, start, end);
        const nn_core::Tensor mb_actions =
            gather_rows(buffer_.actions, act_dim, b_inds, start, end);
        gather(buffer_.log_probs, b_inds, start, end, mb.old_log_probs);
        gather(buffer_.advantages, b_inds, start, end, mb.advantages);
        gather(buffer_.returns, b_inds, start, end, mb.returns);
        gather(buffer_.values, b_inds, start, end, mb.old_values);

        const nn_core::DiagGaussian pi(agent.action_mean(mb_obs), agent.log_std());
        const nn_core::Tensor new_log_probs = pi.log_prob(mb_actions);
        const nn_core::Tensor new_values =
            nn_core::reshape(agent.value(mb_obs), {static_cast<std::int64_t>(end - start)});
        last = ppo_loss(new_log_probs, new_values, pi.entropy(), mb, loss_options);
        const double loss = last.total.item();
        if (!std::isfinite(loss))
          throw Diverged(iteration, loss,
                         "ppo: loss became " + std::to_string(loss) + " at iteration " +
                             std::to_string(iteration) + " (seed " + std::to_string(config_.seed) +
                             ", pg_loss " + std::to_string(last.policy_loss) + ", v_loss " +
                             std::to_string(last.value_loss) + ")");
        optimizer_.zero_grad();
        last.total.backward();
        nn_core::clip_grad_norm_(params, config_.max_grad_norm);
        optimizer_.step();
        clipfrac_sum += last.clip_fraction;
        ++minibatches;
      }
      ++epochs_run;
      if (config_.target_kl && last.approx_kl > *config_.target_kl) break;
    }

    // Record the update.
    iteration_ = iteration;
    env_steps_ += static_cast<std::int64_t>(batch_size);
    session_steps_ += static_cast<std::int64_t>(batch_size);
    episodes_ += tally.count;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - session_start_).count();
    UpdateStats stats;
    stats.iteration = iteration_;
    stats.env_steps = env_steps_;
    stats.episodes = episodes_;
    stats.episodes_in_update = tally.count;
    stats.mean_return = tally.count > 0 ? tally.return_sum / tally.count : nan;
    stats.mean_length = tally.count > 0 ? tally.length_sum / tally.count : nan;
    stats.success_rate =
        tally.with_success > 0 ? static_cast<double>(tally.successes) / tally.with_success : nan;
    stats.learning_rate = optimizer_.lr();
    stats.policy_loss = last.policy_loss;
    stats.value_loss = last.value_loss;
    stats.entropy = last.entropy;
    stats.approx_kl = last.approx_kl;
    stats.clip_fraction = clipfrac_sum / static_cast<double>(minibatches);
    stats.explained_variance = explained_variance(buffer_.values, buffer_.returns);
    stats.steps_per_second = seconds > 0.0 ? session_steps_ / seconds : 0.0;
    stats.epochs_run = epochs_run;
    stats.episode_end_info = std::move(tally.end_info);
    for (EpisodeEndInfo& info : stats.episode_end_info) info.mean /= info.episodes;
    if (update_callback_) update_callback_(stats);
  }
}

void Trainer::EpisodeTally::add(const Trajectory& episode) {
  ++count;
  return_sum += episode.episode_return;
  length_sum += static_cast<double>(episode.length());
  if (episode.has_success) {
    ++with_success;
    successes += episode.success ? 1 : 0;
  }
  for (const auto& [key, value] : episode.final_info) {
    if (key == "success") continue;
    auto info = std::find_if(end_info.begin(), end_info.end(),
                             [&key = key](const EpisodeEndInfo& i) { return i.key == key; });
    if (info == end_info.end()) {
      info = end_info.insert(end_info.end(), EpisodeEndInfo{key, 0, 0.0, value});
    }
    ++info->episodes;
    info->mean += value;
    info->max = std::max(info->max, value);
  }
}

void Trainer::collect_rollout(nn_core::Generator& generator, EpisodeTally& tally) {
  nn_core::NoGradGuard no_grad;
  ActorCritic& agent = policy_.network();
  ObservationNormalizer& normalizer = policy_.observation_normalizer();
  const std::size_t num_envs = envs_.num_envs();
  const std::size_t obs_dim = envs_.obs_dim();
  const std::size_t act_dim = envs_.act_dim();
  const auto envs_shape =
      nn_core::Shape({static_cast<std::int64_t>(num_envs), static_cast<std::int64_t>(obs_dim)});
  std::vector<float> actions, scaled_rewards;
  std::vector<double> raw_rewards(num_envs);
  std::vector<unsigned char> ended(num_envs);
  std::vector<float> final_obs;

  for (std::size_t step = 0; step < buffer_.num_steps; ++step) {
    const std::size_t row = step * num_envs;
    std::copy(next_obs_.begin(), next_obs_.end(), buffer_.observations.begin() + row * obs_dim);
    const nn_core::Tensor obs = nn_core::Tensor::from_vector(envs_shape, next_obs_);
    const nn_core::DiagGaussian pi(agent.action_mean(obs), agent.log_std());
    const nn_core::Tensor action = pi.sample(generator);
    const nn_core::Tensor log_prob = pi.log_prob(action);
    const nn_core::Tensor value = agent.value(obs);
    for (std::size_t e = 0; e < num_envs; ++e) {
      buffer_.values[row + e] = value.data()[e];
      if (step > 0 && !ended[e]) buffer_.next_values[row - num_envs + e] = value.data()[e];
      buffer_.log_probs[row + e] = log_prob.data()[e];
    }
    actions.assign(action.data(), action.data() + num_envs * act_dim);
    std::copy(actions.begin(), actions.end(), buffer_.actions.begin() + row * act_dim);

    envs_.step(actions);

    for (std::size_t e = 0; e < num_envs; ++e) {
      const StepResult& result = envs_.last_result(e);
      raw_rewards[e] = result.reward;
      ended[e] = result.terminated || result.truncated;
      const bool bootstrap = config_.bootstrap_truncation && result.truncated && !result.terminated;
      buffer_.terminated[row + e] = ended[e] && !bootstrap;
      buffer_.truncated[row + e] = bootstrap;
      buffer_.next_values[row + e] = 0.0f;
    }
    reward_scaler_.scale(raw_rewards, ended, scaled_rewards);
    std::copy(scaled_rewards.begin(), scaled_rewards.end(), buffer_.rewards.begin() + row);
    normalizer.update(envs_.observations().data(), num_envs);
    normalize_current_observations();

    // V(final observation) of episodes a time limit cut, to bootstrap from.
    for (std::size_t e = 0; e < num_envs; ++e) {
      if (!buffer_.truncated[row + e]) continue;
      final_obs.resize(obs_dim);
      normalizer.normalize(envs_.last_result(e).observation.data(), 1, final_obs.data());
      const nn_core::Tensor v = agent.value(nn_core::Tensor::from_vector(
          nn_core::Shape({1, static_cast<std::int64_t>(obs_dim)}), final_obs));
      buffer_.next_values[row + e] = v.item();
    }
    for (const Trajectory& episode : envs_.finished_episodes()) tally.add(episode);
  }
  // Bootstrap the last step from the observation the rollout ends on.
  const nn_core::Tensor last_value =
      agent.value(nn_core::Tensor::from_vector(envs_shape, next_obs_));
  const std::size_t last_row = (buffer_.num_steps - 1) * num_envs;
  for (std::size_t e = 0; e < num_envs; ++e)
    if (!ended[e]) buffer_.next_values[last_row + e] = last_value.data()[e];
}

}  // namespace ppo
