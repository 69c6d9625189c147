#include "ddpm_policy/mlp_bc.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "ddpm_policy/checkpoint.hpp"
#include "ddpm_policy/random.hpp"
#include "nn_core/adam.hpp"
#include "nn_core/autograd.hpp"
#include "nn_core/loss.hpp"
#include "nn_core/safetensors.hpp"
#include "prefixed_entries.hpp"
#include "require_field.hpp"

namespace ddpm_policy {
namespace {

using detail::put_prefixed;
using detail::read_counter;
using detail::require_field;
using detail::take_prefixed;

constexpr const char* kFormat = "ddpm_policy.mlp_bc.v1";
// A training state: the policy's entries, "optimizer.*" (Adam's moments and step counts),
// "train.epoch" (epochs completed) and the tensor "train.epoch_losses".
constexpr const char* kCheckpointFormat = "ddpm_policy.mlp_bc_checkpoint.v1";

std::string hidden_text(const std::vector<int>& hidden) {
  std::string text;
  for (const int width : hidden) text += (text.empty() ? "" : ",") + std::to_string(width);
  return text;
}

std::string float_text(float value) {
  std::ostringstream out;
  out << std::setprecision(9) << value;
  return out.str();
}

nn_core::Metadata config_metadata(const MlpBcConfig& config) {
  return {{"config.obs_dim", std::to_string(config.obs_dim)},
          {"config.action_dim", std::to_string(config.action_dim)},
          {"config.hidden", hidden_text(config.hidden)},
          {"config.learning_rate", float_text(config.learning_rate)},
          {"config.weight_decay", float_text(config.weight_decay)},
          {"config.batch_size", std::to_string(config.batch_size)},
          {"config.epochs", std::to_string(config.epochs)},
          {"config.seed", std::to_string(config.seed)}};
}

// Reads metadata entries of one checkpoint, naming the file and key in every error.
class MetadataReader {
 public:
  MetadataReader(const nn_core::Metadata& metadata, std::string path)
      : metadata_(metadata), path_(std::move(path)) {}

  const std::string& text(const std::string& key) const {
    const auto found = metadata_.find(key);
    if (found == metadata_.end()) throw std::invalid_argument(path_ + ": missing metadata " + key);
    return found->second;
  }
  long long integer(const std::string& key) const {
    return parsed<long long>(
        key, [](const std::string& s, std::size_t* used) { return std::stoll(s, used); });
  }
  float number(const std::string& key) const {
    return parsed<float>(
        key, [](const std::string& s, std::size_t* used) { return std::stof(s, used); });
  }
  std::vector<int> integers(const std::string& key) const {
    std::vector<int> values;
    std::istringstream items(text(key));
    for (std::string item; std::getline(items, item, ',');) {
      try {
        std::size_t used = 0;
        values.push_back(std::stoi(item, &used));
        if (used == item.size()) continue;
      } catch (const std::exception&) {
      }
      fail(key, "a comma-separated list of integers");
    }
    return values;
  }

 private:
  template <class T, class Parse>
  T parsed(const std::string& key, Parse parse) const {
    const std::string& value = text(key);
    try {
      std::size_t used = 0;
      const T result = parse(value, &used);
      if (used == value.size()) return result;
    } catch (const std::exception&) {
    }
    fail(key, "a number");
  }
  [[noreturn]] void fail(const std::string& key, const std::string& expected) const {
    throw std::invalid_argument(path_ + ": metadata " + key + " must be " + expected + " (got '" +
                                text(key) + "')");
  }

  const nn_core::Metadata& metadata_;
  std::string path_;
};

MlpBcConfig config_from_metadata(const nn_core::Metadata& metadata, const std::string& path) {
  const MetadataReader read(metadata, path);
  MlpBcConfig config;
  config.obs_dim = static_cast<int>(read.integer("config.obs_dim"));
  config.action_dim = static_cast<int>(read.integer("config.action_dim"));
  config.hidden = read.integers("config.hidden");
  config.learning_rate = read.number("config.learning_rate");
  config.weight_decay = read.number("config.weight_decay");
  config.batch_size = static_cast<int>(read.integer("config.batch_size"));
  config.epochs = static_cast<int>(read.integer("config.epochs"));
  config.seed = static_cast<std::uint64_t>(read.integer("config.seed"));
  config.validate(path);
  return config;
}

nn_core::Tensor batch_tensor(const RowMatrix& rows) {
  return nn_core::Tensor::from_vector(nn_core::Shape({rows.rows(), rows.cols()}),
                                      std::vector<float>(rows.data(), rows.data() + rows.size()));
}

RowMatrix gathered(const RowMatrix& rows, const std::vector<int>& order, int begin, int end) {
  RowMatrix batch(end - begin, rows.cols());
  for (int i = begin; i < end; ++i) batch.row(i - begin) = rows.row(order[i]);
  return batch;
}

MlpBcConfig config_for_data(MlpBcConfig config, const std::vector<Trajectory>& trajectories) {
  take_dims_from_data(trajectories, config.obs_dim, config.action_dim, "train_mlp_bc");
  config.validate("train_mlp_bc");
  return config;
}

// The entries of a policy file: weights, normalisers and config, tagged `format`.
nn_core::Checkpoint policy_entries(const MlpBcConfig& config, const PolicyNormalizer& normalizer,
                                   const nn_core::Sequential& network, const char* format) {
  nn_core::Checkpoint file;
  put_prefixed("model.", network.state_dict(), file.tensors);
  put_normalizer_tensors(normalizer, file.tensors);
  file.metadata = config_metadata(config);
  file.metadata["format"] = format;
  return file;
}

void load_weights(nn_core::Sequential& network, const nn_core::StateDict& tensors,
                  const std::string& path) {
  try {
    network.load_state_dict(take_prefixed("model.", tensors));
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(path + ": model.* weights: " + error.what());
  }
}

void save_training_checkpoint(const std::string& path, const MlpBcConfig& config,
                              const PolicyNormalizer& normalizer,
                              const nn_core::Sequential& network, const nn_core::Adam& optimizer,
                              const std::vector<float>& epoch_losses) {
  nn_core::Checkpoint file = policy_entries(config, normalizer, network, kCheckpointFormat);
  const nn_core::Checkpoint adam = optimizer.state_dict();
  put_prefixed("optimizer.", adam.tensors, file.tensors);
  put_prefixed("optimizer.", adam.metadata, file.metadata);
  file.metadata["train.epoch"] = std::to_string(epoch_losses.size());
  file.tensors["train.epoch_losses"] = nn_core::Tensor::from_vector(
      nn_core::Shape({static_cast<int64_t>(epoch_losses.size())}), epoch_losses);
  nn_core::save_safetensors(path, file);
}

// Restores the training state of the checkpoint at `path` into `network` and `optimizer` and
// returns the losses of the epochs it had completed. Throws std::invalid_argument starting with
// `path` if it belongs to another training (another config, or normalisers fitted on other data)
// or is malformed.
std::vector<float> resume_training(const std::string& path, const MlpBcConfig& config,
                                   const PolicyNormalizer& normalizer, nn_core::Sequential& network,
                                   nn_core::Adam& optimizer) {
  const nn_core::Checkpoint file = load_safetensors_of_format(path, kCheckpointFormat);
  const std::string start_again = ": it belongs to another training; delete it to start again";
  for (const auto& [key, ours] : config_metadata(config)) {
    const auto theirs = file.metadata.find(key);
    if (theirs == file.metadata.end() || theirs->second != ours) {
      throw std::invalid_argument(
          path + ": metadata " + key + " is '" +
          (theirs == file.metadata.end() ? std::string("missing") : theirs->second) +
          "', this training's is '" + ours + "'" + start_again);
    }
  }
  nn_core::StateDict fitted;
  put_normalizer_tensors(normalizer, fitted);
  for (const auto& [name, tensor] : fitted) {
    const auto stored = file.tensors.find(name);
    if (stored == file.tensors.end() || stored->second.to_vector() != tensor.to_vector()) {
      throw std::invalid_argument(path + ": " + name + " differs from the data's" + start_again);
    }
  }
  load_weights(network, file.tensors, path);
  try {
    optimizer.load_state_dict(
        {take_prefixed("optimizer.", file.tensors), take_prefixed("optimizer.", file.metadata)});
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(path + ": optimizer.* state: " + error.what());
  }
  const int epochs = read_counter<int>(file.metadata, "train.epoch", path);
  const auto losses = file.tensors.find("train.epoch_losses");
  if (epochs < 1 || epochs > config.epochs || losses == file.tensors.end() ||
      losses->second.numel() != epochs) {
    throw std::invalid_argument(
        path + ": train.epoch must be in [1, " + std::to_string(config.epochs) +
        "] with that many train.epoch_losses (got " + std::to_string(epochs) + ")");
  }
  return losses->second.to_vector();
}

}  // namespace

void MlpBcConfig::validate(const std::string& where) const {
  require_field(obs_dim > 0, where, "obs_dim", "> 0", obs_dim);
  require_field(action_dim > 0, where, "action_dim", "> 0", action_dim);
  require_field(!hidden.empty(), where, "hidden", "at least one layer width", "[]");
  for (const int width : hidden) {
    require_field(width >= 1, where, "hidden", "widths >= 1", "[" + hidden_text(hidden) + "]");
  }
  require_field(learning_rate > 0.0f && std::isfinite(learning_rate), where, "learning_rate",
                "finite and > 0", learning_rate);
  require_field(weight_decay >= 0.0f && std::isfinite(weight_decay), where, "weight_decay",
                "finite and >= 0", weight_decay);
  require_field(batch_size >= 1, where, "batch_size", ">= 1", batch_size);
  require_field(epochs >= 1, where, "epochs", ">= 1", epochs);
}

std::shared_ptr<nn_core::Sequential> make_mlp_bc_network(const MlpBcConfig& config,
                                                         nn_core::Generator& generator) {
  nn_core::MlpOptions options;
  options.in_features = config.obs_dim;
  options.hidden.assign(config.hidden.begin(), config.hidden.end());
  options.out_features = config.action_dim;
  options.activation = nn_core::Activation::kReLU;
  std::shared_ptr<nn_core::Sequential> network = nn_core::make_mlp(options, generator);
  network->push_back(std::make_shared<nn_core::Tanh>());  // robomimic ActorNetwork: tanh output
  return network;
}

MlpBcPolicy::MlpBcPolicy(MlpBcConfig config, PolicyNormalizer normalizer,
                         std::shared_ptr<nn_core::Sequential> network)
    : config_(std::move(config)), normalizer_(std::move(normalizer)), network_(std::move(network)) {
  if (!network_ || normalizer_.obs.dim() != config_.obs_dim ||
      normalizer_.action.dim() != config_.action_dim) {
    throw std::invalid_argument(
        "MlpBcPolicy: normaliser sizes (" + std::to_string(normalizer_.obs.dim()) + ", " +
        std::to_string(normalizer_.action.dim()) + ") differ from the config's (" +
        std::to_string(config_.obs_dim) + ", " + std::to_string(config_.action_dim) + ")");
  }
  network_->eval();
}

Eigen::VectorXf MlpBcPolicy::act(const Eigen::VectorXf& observation) const {
  if (observation.size() != config_.obs_dim || !observation.allFinite()) {
    throw std::invalid_argument("MlpBcPolicy::act: the observation must have " +
                                std::to_string(config_.obs_dim) + " finite entries (got " +
                                std::to_string(observation.size()) +
                                (observation.allFinite() ? ")" : ", not all finite)"));
  }
  const nn_core::NoGradGuard no_grad;
  const RowMatrix normalized = normalizer_.obs.normalize(observation.transpose());
  const nn_core::Tensor output = network_->forward(batch_tensor(normalized));
  const RowMatrix action = normalizer_.action.unnormalize(
      Eigen::Map<const RowMatrix>(output.data(), 1, config_.action_dim));
  return action.row(0).transpose();
}

void MlpBcPolicy::save(const std::string& path) const {
  nn_core::save_safetensors(path, policy_entries(config_, normalizer_, *network_, kFormat));
}

MlpBcPolicy MlpBcPolicy::load(const std::string& path) {
  const nn_core::Checkpoint file = load_safetensors_of_format(path, kFormat);
  const MlpBcConfig config = config_from_metadata(file.metadata, path);
  PolicyNormalizer normalizer =
      read_normalizer_tensors(file.tensors, config.obs_dim, config.action_dim, path);
  nn_core::Generator unused_init(0);
  std::shared_ptr<nn_core::Sequential> network = make_mlp_bc_network(config, unused_init);
  load_weights(*network, file.tensors, path);
  return MlpBcPolicy(config, std::move(normalizer), std::move(network));
}

MlpBcTrainResult train_mlp_bc(const MlpBcTrainRequest& request) {
  const MlpBcConfig config = config_for_data(request.config, request.trajectories);
  const RowMatrix raw_obs = stack_observations(request.trajectories);
  const RowMatrix raw_actions = stack_actions(request.trajectories);
  PolicyNormalizer normalizer{MinMaxNormalizer::fit(raw_obs), MinMaxNormalizer::fit(raw_actions)};
  const RowMatrix obs = normalizer.obs.normalize(raw_obs);
  const RowMatrix actions = normalizer.action.normalize(raw_actions);

  nn_core::Generator init(config.seed);
  std::shared_ptr<nn_core::Sequential> network = make_mlp_bc_network(config, init);
  nn_core::AdamOptions adam;
  adam.lr = config.learning_rate;
  adam.weight_decay = config.weight_decay;
  nn_core::Adam optimizer(network->parameters(), adam);

  const std::string& checkpoint = request.checkpoint_path;
  std::vector<float> epoch_losses;
  if (!checkpoint.empty() && std::filesystem::exists(checkpoint)) {
    epoch_losses = resume_training(checkpoint, config, normalizer, *network, optimizer);
    if (request.progress != nullptr) {
      *request.progress << "bc: resuming from " << checkpoint << " after epoch "
                        << epoch_losses.size() << std::endl;
    }
  }
  const int first_epoch = static_cast<int>(epoch_losses.size());
  const int last_epoch = request.stop_after_epoch > 0
                             ? std::min(config.epochs, request.stop_after_epoch)
                             : config.epochs;
  const int samples = static_cast<int>(obs.rows());
  const int batches = (samples + config.batch_size - 1) / config.batch_size;
  const auto start = std::chrono::steady_clock::now();
  network->train();
  for (int epoch = first_epoch; epoch < last_epoch; ++epoch) {
    Rng rng = epoch_generator(config.seed, epoch);
    const std::vector<int> order = shuffled_indices(samples, rng);
    double loss_sum = 0.0;
    for (int b = 0; b < batches; ++b) {
      const int begin = b * config.batch_size;
      const int end = std::min(begin + config.batch_size, samples);
      const nn_core::Tensor predicted =
          network->forward(batch_tensor(gathered(obs, order, begin, end)));
      const nn_core::Tensor loss =
          nn_core::mse_loss(predicted, batch_tensor(gathered(actions, order, begin, end)));
      optimizer.zero_grad();
      loss.backward();
      optimizer.step();
      loss_sum += loss.item();
    }
    const float epoch_loss = static_cast<float>(loss_sum / batches);
    if (!std::isfinite(epoch_loss)) {
      throw std::runtime_error("train_mlp_bc: non-finite loss in epoch " +
                               std::to_string(epoch + 1));
    }
    epoch_losses.push_back(epoch_loss);
    if (!checkpoint.empty()) {
      save_training_checkpoint(checkpoint, config, normalizer, *network, optimizer, epoch_losses);
    }
    if (request.progress != nullptr) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      *request.progress << "bc epoch " << epoch + 1 << "/" << config.epochs << " loss "
                        << epoch_loss << " " << std::fixed << std::setprecision(1) << elapsed
                        << " s ETA "
                        << elapsed / (epoch + 1 - first_epoch) * (config.epochs - epoch - 1) << " s"
                        << std::defaultfloat << std::setprecision(6) << std::endl;
    }
  }
  return {MlpBcPolicy(config, std::move(normalizer), std::move(network)), std::move(epoch_losses),
          first_epoch};
}

}  // namespace ddpm_policy
