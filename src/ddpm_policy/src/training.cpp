#include "ddpm_policy/training.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "ddpm_policy/config_fields.hpp"
#include "ddpm_policy/noise_schedule.hpp"
#include "ddpm_policy/random.hpp"
#include "ddpm_policy/window_dataset.hpp"

namespace ddpm_policy {
namespace {

using Clock = std::chrono::steady_clock;

std::string diverged_message(int64_t step, float loss) {
  std::ostringstream message;
  message << "training diverged at step " << step << ": loss " << loss;
  return message.str();
}

/// Fills obs_dim/action_dim from the data when unset and checks them otherwise.
Config config_for_data(Config config, const std::vector<Trajectory>& trajectories) {
  take_dims_from_data(trajectories, config.obs_dim, config.action_dim, "train");
  config.validate("train");
  return config;
}

/// The first config field in which a resumed checkpoint differs from the request, or "";
/// the logging and checkpoint periods may change, as they do not alter the result.
std::string first_difference(const Config& saved, const Config& requested) {
  const auto a = config_to_metadata(saved);
  const auto b = config_to_metadata(requested);
  for (const auto& entry : a) {
    const bool bookkeeping =
        entry.first == "config.log_every_steps" || entry.first == "config.checkpoint_every_epochs";
    if (!bookkeeping && b.at(entry.first) != entry.second) {
      return entry.first + " (checkpoint " + entry.second + ", requested " + b.at(entry.first) +
             ")";
    }
  }
  return "";
}

std::vector<Trajectory> normalized(const std::vector<Trajectory>& trajectories,
                                   const PolicyNormalizer& normalizer) {
  std::vector<Trajectory> result;
  result.reserve(trajectories.size());
  for (const Trajectory& trajectory : trajectories) {
    result.push_back({normalizer.obs.normalize(trajectory.observations),
                      normalizer.action.normalize(trajectory.actions)});
  }
  return result;
}

nn_core::Tensor to_tensor(const RowMatrix& values, int64_t batch) {
  const int64_t rows = values.rows() / batch;
  return nn_core::Tensor::from_vector(
      nn_core::Shape({batch, rows, static_cast<int64_t>(values.cols())}),
      std::vector<float>(values.data(), values.data() + values.size()));
}

std::string duration_text(double seconds) {
  const auto total = static_cast<long long>(seconds);
  std::ostringstream out;
  if (total >= 3600) out << total / 3600 << "h";
  if (total >= 60)
    out << std::setw(total >= 3600 ? 2 : 1) << std::setfill('0') << (total / 60) % 60 << "m";
  out << std::setw(total >= 60 ? 2 : 1) << std::setfill('0') << total % 60 << "s";
  return out.str();
}

}  // namespace

nn_core::EMAOptions ema_options(const Config& config) {
  nn_core::EMAOptions options;
  options.update_after_step = config.ema_update_after_step;
  options.inv_gamma = config.ema_inv_gamma;
  options.power = config.ema_power;
  options.min_value = config.ema_min_decay;
  options.max_value = config.ema_max_decay;
  return options;
}

float train_step(DiffusionTransformer& model, nn_core::Optimizer& optimizer,
                 const NoiseSchedule& schedule, const RowMatrix& obs, const RowMatrix& actions,
                 nn_core::Generator& generator) {
  const int batch = static_cast<int>(obs.rows() / model.config().obs_steps);
  std::vector<int> timesteps(batch);
  for (int& t : timesteps) t = static_cast<int>(generator.below(schedule.num_timesteps()));
  const RowMatrix noise = standard_normal(actions.rows(), actions.cols(), generator);
  const RowMatrix noisy = schedule.add_noise(actions, noise, timesteps);
  const nn_core::Tensor predicted =
      model.forward(to_tensor(noisy, batch), timesteps, to_tensor(obs, batch));
  const nn_core::Tensor loss = nn_core::mse_loss(predicted, to_tensor(noise, batch));
  optimizer.zero_grad();
  loss.backward();
  optimizer.step();
  return loss.item();
}

Diverged::Diverged(int64_t step_, float loss_)
    : std::runtime_error(diverged_message(step_, loss_)), step(step_), loss(loss_) {}

TrainResult train(const TrainRequest& request) {
  const Config config = config_for_data(request.config, request.trajectories);
  const std::string checkpoint_path =
      request.output_dir.empty()
          ? ""
          : (std::filesystem::path(request.output_dir) / "checkpoint.safetensors").string();
  const bool resuming =
      request.resume && !checkpoint_path.empty() && std::filesystem::exists(checkpoint_path);

  TrainResult result;
  TrainingState& state = result.state;
  if (resuming) {
    state = load_checkpoint(checkpoint_path);
    const std::string difference = first_difference(state.config, config);
    if (!difference.empty()) {
      throw std::invalid_argument(checkpoint_path +
                                  ": cannot resume with a different config: " + difference);
    }
  } else {
    state.config = config;
    state.normalizer = {MinMaxNormalizer::fit(stack_observations(request.trajectories)),
                        MinMaxNormalizer::fit(stack_actions(request.trajectories))};
    nn_core::Generator init(config.seed);
    state.model = std::make_shared<DiffusionTransformer>(config, init);
    state.ema_model = std::make_shared<DiffusionTransformer>(config, init);
    state.ema_model->load_state_dict(state.model->state_dict());
  }
  state.ema_model->eval();
  nn_core::EMAModel ema(*state.ema_model, ema_options(config));  // DP: starts at the model
  if (resuming) ema.load_state_dict(state.ema_state);
  const auto sync_ema = [&state, &ema]() {
    ema.copy_to(*state.ema_model);
    state.ema_state = ema.state_dict();
  };
  result.first_epoch = state.epoch;

  const WindowDataset dataset(
      normalized(request.trajectories, state.normalizer),
      WindowShape{config.obs_steps, config.horizon, config.pad_before(), config.pad_after()});
  const NoiseSchedule schedule = NoiseSchedule::from_config(config);
  const int batches_per_epoch = (dataset.size() + config.batch_size - 1) / config.batch_size;
  const int64_t total_steps = static_cast<int64_t>(batches_per_epoch) * config.epochs;

  nn_core::AdamWOptions adam;
  adam.lr = config.learning_rate;
  adam.beta1 = config.adam_beta1;
  adam.beta2 = config.adam_beta2;
  adam.eps = config.adam_eps;
  adam.weight_decay = config.weight_decay;
  nn_core::AdamW optimizer(state.model->optim_groups(config.weight_decay), adam);
  if (resuming) optimizer.load_state_dict(state.optimizer_state);
  if (config.warmup_steps > total_steps) {
    throw std::invalid_argument(
        "train: warmup_steps (" + std::to_string(config.warmup_steps) +
        ") exceeds the optimiser steps of the run (" + std::to_string(total_steps) + " = epochs " +
        std::to_string(config.epochs) + " x " + std::to_string(batches_per_epoch) + " batches)");
  }
  const nn_core::CosineWarmupSchedule lr_schedule(config.warmup_steps, total_steps);

  std::ofstream loss_log;
  if (!request.output_dir.empty()) {
    std::filesystem::create_directories(request.output_dir);
    const auto log_path = std::filesystem::path(request.output_dir) / "loss.csv";
    loss_log.open(log_path, resuming ? std::ios::app : std::ios::trunc);
    if (!loss_log) throw std::invalid_argument(log_path.string() + ": cannot write the loss log");
    if (!resuming) loss_log << "epoch,step,loss,lr\n";
  }

  const int last_epoch = request.stop_after_epoch >= 0
                             ? std::min(request.stop_after_epoch, config.epochs)
                             : config.epochs;
  const auto start_time = Clock::now();
  const int64_t start_step = state.step;
  RowMatrix obs;
  RowMatrix actions;
  for (int epoch = state.epoch; epoch < last_epoch; ++epoch) {
    nn_core::Generator generator = epoch_generator(config.seed, epoch);
    const std::vector<int> order = shuffled_indices(dataset.size(), generator);
    state.model->train();
    double epoch_loss = 0.0;
    for (int batch_index = 0; batch_index < batches_per_epoch; ++batch_index) {
      const int begin = batch_index * config.batch_size;
      const int end = std::min(begin + config.batch_size, dataset.size());
      dataset.gather(std::vector<int>(order.begin() + begin, order.begin() + end), obs, actions);
      lr_schedule.apply(optimizer, state.step);
      const double lr = optimizer.lr();
      const float loss_value =
          train_step(*state.model, optimizer, schedule, obs, actions, generator);
      if (!std::isfinite(loss_value)) throw Diverged(state.step, loss_value);
      ema.step(*state.model);
      ++state.step;
      epoch_loss += loss_value;

      if (state.step % config.log_every_steps == 0) {
        if (loss_log.is_open())
          loss_log << epoch << ',' << state.step << ',' << loss_value << ',' << lr << '\n';
        if (request.progress != nullptr) {
          const double elapsed = std::chrono::duration<double>(Clock::now() - start_time).count();
          const double rate = static_cast<double>(state.step - start_step) / elapsed;
          *request.progress << "epoch " << epoch + 1 << "/" << config.epochs << " step "
                            << state.step << "/" << total_steps << " loss " << loss_value << " lr "
                            << lr << " " << std::fixed << std::setprecision(1) << rate
                            << " steps/s ETA "
                            << duration_text(static_cast<double>(total_steps - state.step) / rate)
                            << std::defaultfloat << std::setprecision(6) << std::endl;
        }
      }
    }
    result.epoch_losses.push_back(static_cast<float>(epoch_loss / batches_per_epoch));
    state.epoch = epoch + 1;
    const bool checkpoint_due =
        (state.epoch % config.checkpoint_every_epochs == 0) || state.epoch == last_epoch;
    if (!checkpoint_path.empty() && checkpoint_due) {
      sync_ema();
      state.optimizer_state = optimizer.state_dict();
      save_checkpoint(checkpoint_path, state);
      loss_log.flush();  // the log never lags the checkpoint a resume continues from
    }
  }
  sync_ema();
  state.optimizer_state = optimizer.state_dict();
  return result;
}

}  // namespace ddpm_policy
