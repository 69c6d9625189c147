// ddpm_train: fits the diffusion policy on a trajectory dataset file (HDF5, robomimic layout) and
// writes OUT/checkpoint.safetensors (the policy) and OUT/loss.csv.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <iostream>
#include <string>
#include <type_traits>

#include "ddpm_policy/config_fields.hpp"
#include "ddpm_policy/hdf5_trajectories.hpp"
#include "ddpm_policy/training.hpp"

namespace {

using ddpm_policy::BetaSchedule;
using ddpm_policy::SamplerKind;

template <class Enum>
void add_enum_option(CLI::App& app, const std::string& flag, Enum& field, const char* help,
                     const std::map<std::string, Enum>& names) {
  app.add_option(flag, field, help)
      ->transform(CLI::CheckedTransformer(names, CLI::ignore_case))
      ->capture_default_str();
}

/// One flag per config field (--horizon, --n-layer, ...), with the field's help text; obs_dim
/// and action_dim come from the dataset.
void add_config_options(CLI::App& app, ddpm_policy::Config& config) {
  ddpm_policy::visit_config_fields(config, [&](const char* name, auto& field, const char* help) {
    std::string flag = "--" + std::string(name);
    for (char& c : flag) c = c == '_' ? '-' : c;
    using Field = std::decay_t<decltype(field)>;
    if constexpr (std::is_same_v<Field, BetaSchedule>) {
      add_enum_option(app, flag, field, help, ddpm_policy::beta_schedule_names());
    } else if constexpr (std::is_same_v<Field, SamplerKind>) {
      add_enum_option(app, flag, field, help, ddpm_policy::sampler_names());
    } else if (flag != "--obs-dim" && flag != "--action-dim") {
      app.add_option(flag, field, help)->capture_default_str();
    }
  });
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Train a DDPM diffusion-transformer policy on a trajectory dataset."};
  std::string dataset;
  std::string output_dir;
  bool successful_only = false;
  bool resume = false;
  bool quiet = false;
  ddpm_policy::Config config;
  app.add_option("--dataset", dataset, "HDF5 file with data/demo_N/{obs, actions}")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--out", output_dir, "output directory (checkpoint.safetensors, loss.csv)")
      ->required();
  app.add_flag("--successful-only", successful_only, "keep only demos with success = 1");
  app.add_flag("--resume", resume, "continue from OUT/checkpoint.safetensors if it exists");
  app.add_flag("--quiet", quiet, "no progress lines");
  add_config_options(app, config);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error) == 0 ? 0 : 2;  // --help exits 0; bad flags exit 2
  }

  try {
    ddpm_policy::TrainRequest request;
    request.config = config;
    request.trajectories = ddpm_policy::read_hdf5_trajectories({dataset, successful_only});
    request.output_dir = output_dir;
    request.resume = resume;
    request.progress = quiet ? nullptr : &std::cout;
    const ddpm_policy::TrainResult result = ddpm_policy::train(request);
    std::cout << "trained " << result.state.epoch << " epochs, " << result.state.step
              << " steps; final epoch loss "
              << (result.epoch_losses.empty() ? 0.0f : result.epoch_losses.back()) << "; policy "
              << output_dir << "/checkpoint.safetensors\n";
  } catch (const std::exception& error) {
    std::cerr << "error: " << error.what() << "\n";
    return 2;
  }
  return 0;
}
