#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>

#include "distill_pipeline/pipeline_config.hpp"

namespace {

const std::filesystem::path kConfigDir = DISTILL_PIPELINE_SOURCE_CONFIG_DIR;

std::string read(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// A copy of the Feeding tiny preset with `pattern` replaced by `replacement`.
std::filesystem::path edited_preset(const std::string& pattern, const std::string& replacement) {
  const std::string text = std::regex_replace(read(kConfigDir / "feeding" / "tiny.yaml"),
                                              std::regex(pattern), replacement);
  const auto path = std::filesystem::temp_directory_path() /
                    ("dp_config_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << text;
  return path;
}

testing::Matcher<std::function<void()>> fails_with(const std::string& message) {
  return testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr(message));
}

// Every config shipped in config/<folder>/, each with the evening preset of its task and its path;
// each file is named after its task. Returns how many there were.
int for_each_shipped_variant(const std::string& folder,
                             const std::function<void(const distill_pipeline::PipelineConfig&,
                                                      const distill_pipeline::PipelineConfig&,
                                                      const std::filesystem::path&)>& check) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kConfigDir / folder)) {
    const distill_pipeline::PipelineConfig config =
        distill_pipeline::load_pipeline_config(entry.path());
    const distill_pipeline::PipelineConfig evening = distill_pipeline::load_pipeline_config(
        distill_pipeline::preset_path(kConfigDir, config.task, "evening"));
    EXPECT_EQ(entry.path().filename().string().rfind(config.task + "_", 0), 0u) << entry.path();
    check(config, evening, entry.path());
    ++count;
  }
  return count;
}

TEST(PipelineConfig, EveryShippedPresetLoadsAndRoundTripsThroughItsCanonicalYaml) {
  for (const std::string& task : distill_pipeline::known_tasks()) {
    for (const std::string& preset : distill_pipeline::known_presets()) {
      const auto path = distill_pipeline::preset_path(kConfigDir, task, preset);
      const distill_pipeline::PipelineConfig config = distill_pipeline::load_pipeline_config(path);
      EXPECT_EQ(config.task, task);
      EXPECT_EQ(config.preset, preset);
      EXPECT_EQ(config.ppo.seed, config.seed);
      EXPECT_EQ(config.ddpm.seed, config.seed + 1);
      ASSERT_TRUE(config.bc.has_value()) << path;  // every preset trains the baseline
      EXPECT_EQ(config.bc->seed, config.seed + 2);
      const std::string canonical = distill_pipeline::to_yaml(config);
      const auto copy = std::filesystem::temp_directory_path() /
                        ("dp_canonical_" + std::to_string(::getpid()) + ".yaml");
      std::ofstream(copy) << canonical;
      EXPECT_EQ(distill_pipeline::to_yaml(distill_pipeline::load_pipeline_config(copy)), canonical)
          << path;
      std::filesystem::remove(copy);
    }
  }
}

TEST(PipelineConfig, PaperAndEveningPresetsCarryThePapersBudgets) {
  for (const std::string preset : {"paper", "evening"}) {
    const auto load = [&preset](const std::string& task) {
      return distill_pipeline::load_pipeline_config(
          distill_pipeline::preset_path(kConfigDir, task, preset));
    };
    EXPECT_EQ(load("feeding").ppo.total_timesteps, 400000) << preset;
    EXPECT_EQ(load("drinking").ppo.total_timesteps, 1000000) << preset;
    EXPECT_EQ(load("arm_manipulation").ppo.total_timesteps, 1000000) << preset;
    EXPECT_EQ(load("bed_bathing").ppo.total_timesteps, 2000000) << preset;
    for (const std::string& task : distill_pipeline::known_tasks()) {
      EXPECT_EQ(load(task).collect.target_successes, 1000) << preset << " " << task;
      EXPECT_GE(load(task).eval.episodes, 200) << preset << " " << task;
      EXPECT_TRUE(load(task).env.terminate_on_success) << preset << " " << task;
    }
  }
}

TEST(PipelineConfig, EveryShippedAblationLoadsAndKeepsItsTasksEveningPpoAndEvaluation) {
  const int ablations = for_each_shipped_variant(
      "ablations", [](const auto& config, const auto& evening, const auto& path) {
        // --reuse needs the evening run's PPO stage: same task, seed, env and ppo section.
        EXPECT_EQ(config.seed, evening.seed) << path;
        EXPECT_EQ(ppo::to_yaml(config.ppo), ppo::to_yaml(evening.ppo)) << path;
        EXPECT_EQ(config.eval.episodes, evening.eval.episodes) << path;
        EXPECT_EQ(config.eval.first_seed, evening.eval.first_seed) << path;
      });
  EXPECT_GE(ablations, 9);
}

TEST(PipelineConfig, EveryShippedFaithfulnessCheckChangesOnlyPpoAgainstTheEveningPreset) {
  // config/faithfulness/: the evening preset with another PPO, to ask whether PPO is the reason a
  // task's success rate differs from the paper's; everything else is the evening preset's.
  const int checks = for_each_shipped_variant(
      "faithfulness", [](const auto& config, const auto& evening, const auto& path) {
        EXPECT_EQ(config.seed, evening.seed) << path;
        EXPECT_EQ(config.env.terminate_on_success, evening.env.terminate_on_success) << path;
        EXPECT_EQ(config.ppo.total_timesteps, evening.ppo.total_timesteps) << path;
        EXPECT_NE(ppo::to_yaml(config.ppo), ppo::to_yaml(evening.ppo)) << path;
        EXPECT_EQ(config.collect.target_successes, evening.collect.target_successes) << path;
        EXPECT_EQ(config.eval.episodes, evening.eval.episodes) << path;
        EXPECT_EQ(config.eval.first_seed, evening.eval.first_seed) << path;
      });
  EXPECT_GE(checks, 1);
}

TEST(PipelineConfig, SetSeedMovesEveryDerivedSeed) {
  distill_pipeline::PipelineConfig config;
  config.bc.emplace();
  distill_pipeline::set_seed(config, 17);
  EXPECT_EQ(config.seed, 17u);
  EXPECT_EQ(config.ppo.seed, 17u);
  EXPECT_EQ(config.ddpm.seed, 18u);
  EXPECT_EQ(config.bc->seed, 19u);
}

TEST(PipelineConfig, TheBcSectionIsReadAndAConfigWithoutItKeepsItsCanonicalYaml) {
  const distill_pipeline::PipelineConfig tiny = distill_pipeline::load_pipeline_config(
      distill_pipeline::preset_path(kConfigDir, "feeding", "tiny"));
  ASSERT_TRUE(tiny.bc.has_value());
  EXPECT_EQ(tiny.bc->hidden, (std::vector<int>{32, 32}));
  EXPECT_EQ(tiny.bc->batch_size, 32);
  EXPECT_EQ(tiny.bc->epochs, 2);
  EXPECT_FLOAT_EQ(tiny.bc->learning_rate, 1e-4f);

  // Run directories made before the baseline existed have no bc section: they still load, skip
  // the stage, and their canonical YAML (and so their config hash) has no bc section either.
  const auto path = edited_preset("\nbc:[^\n]*\n(  [^\n]*\n)*", "\n");
  const distill_pipeline::PipelineConfig without = distill_pipeline::load_pipeline_config(path);
  EXPECT_FALSE(without.bc.has_value());
  EXPECT_THAT(distill_pipeline::to_yaml(without), testing::Not(testing::HasSubstr("bc:")));
  EXPECT_THAT(distill_pipeline::to_yaml(tiny), testing::HasSubstr("bc:"));
  std::filesystem::remove(path);
}

TEST(PipelineConfig, TrainingThreadsAreReadAndAConfigWithoutThemKeepsItsCanonicalYaml) {
  const distill_pipeline::PipelineConfig evening = distill_pipeline::load_pipeline_config(
      distill_pipeline::preset_path(kConfigDir, "arm_manipulation", "evening"));
  EXPECT_EQ(evening.bc_threads, 2);
  EXPECT_EQ(evening.ddpm_threads, 2);
  const YAML::Node written = YAML::Load(distill_pipeline::to_yaml(evening));
  EXPECT_EQ(written["bc"]["threads"].as<int>(), 2);
  EXPECT_EQ(written["ddpm"]["threads"].as<int>(), 2);

  // Configs made before the field existed (the tiny presets still) train on one thread, and their
  // canonical YAML, and so the hash that lets their run directories resume, has no such field.
  const distill_pipeline::PipelineConfig tiny = distill_pipeline::load_pipeline_config(
      distill_pipeline::preset_path(kConfigDir, "feeding", "tiny"));
  EXPECT_EQ(tiny.bc_threads, 1);
  EXPECT_EQ(tiny.ddpm_threads, 1);
  const YAML::Node tiny_written = YAML::Load(distill_pipeline::to_yaml(tiny));
  EXPECT_FALSE(tiny_written["bc"]["threads"].IsDefined());
  EXPECT_FALSE(tiny_written["ddpm"]["threads"].IsDefined());
}

TEST(PipelineConfig, TheSamplingNoiseScaleIsOptionalAndWrittenOnlyWhenSet) {
  const distill_pipeline::PipelineConfig tiny = distill_pipeline::load_pipeline_config(
      distill_pipeline::preset_path(kConfigDir, "feeding", "tiny"));
  EXPECT_EQ(tiny.ddpm_noise_scale, 1.0f);
  EXPECT_FALSE(YAML::Load(distill_pipeline::to_yaml(tiny))["ddpm"]["noise_scale"].IsDefined());
  const auto path = edited_preset("  n_emb: 32", "  n_emb: 32\n  noise_scale: 0.25");
  const distill_pipeline::PipelineConfig cooled = distill_pipeline::load_pipeline_config(path);
  EXPECT_EQ(cooled.ddpm_noise_scale, 0.25f);
  const std::string written = distill_pipeline::to_yaml(cooled);
  EXPECT_EQ(YAML::Load(written)["ddpm"]["noise_scale"].as<float>(), 0.25f);
  std::ofstream(path) << written;
  EXPECT_EQ(distill_pipeline::load_pipeline_config(path).ddpm_noise_scale, 0.25f);
  std::filesystem::remove(path);
}

TEST(PipelineConfig, RejectsUnknownTasksAndPresets) {
  EXPECT_THAT([] { distill_pipeline::preset_path(kConfigDir, "cooking", "quick"); },
              fails_with("unknown task 'cooking' (expected one of: feeding, drinking"));
  EXPECT_THAT([] { distill_pipeline::preset_path(kConfigDir, "feeding", "huge"); },
              fails_with("unknown preset 'huge' (expected one of: quick, evening, paper, tiny)"));
}

TEST(PipelineConfig, NamesTheFileAndFieldOfEveryBadValue) {
  const auto name = [](const std::filesystem::path& p) { return "config " + p.string() + ": "; };
  auto path = edited_preset("episodes: 6", "episodes: -5");
  EXPECT_THAT([&] { distill_pipeline::load_pipeline_config(path); },
              fails_with(name(path) + "eval.episodes must be in [1, 2147483647] (got -5)"));
  path = edited_preset("  target_successes: 4", "  target_successes: many");
  EXPECT_THAT([&] { distill_pipeline::load_pipeline_config(path); },
              fails_with(name(path) + "collect.target_successes must be an integer (got 'many')"));
  path = edited_preset("  max_episodes: 8 .*\n", "");
  EXPECT_THAT([&] { distill_pipeline::load_pipeline_config(path); },
              fails_with(name(path) + "collect.max_episodes is missing"));
  path = edited_preset("  n_emb: 32", "  n_emb: 32\n  n_embd: 32");
  EXPECT_THAT([&] { distill_pipeline::load_pipeline_config(path); },
              fails_with(name(path) + "ddpm.n_embd is not a known field"));
  path = edited_preset("n_emb: 32", "n_emb: 33");
  EXPECT_THAT([&] { distill_pipeline::load_pipeline_config(path); },
              fails_with(name(path) + "ddpm.n_emb must be even and >= 4 (got 33)"));
  path = edited_preset("sampler: ddim", "sampler: euler");
  EXPECT_THAT([&] { distill_pipeline::load_pipeline_config(path); },
              fails_with(name(path) + "ddpm.sampler must be ddim or ddpm (got 'euler')"));
  path = edited_preset("  mode: stochastic", "  mode: greedy");
  EXPECT_THAT(
      [&] { distill_pipeline::load_pipeline_config(path); },
      fails_with(name(path) + "collect.mode must be deterministic or stochastic (got 'greedy')"));
  path = edited_preset("  total_timesteps: 1600", "  total_timesteps: 1600\n  seed: 3");
  EXPECT_THAT([&] { distill_pipeline::load_pipeline_config(path); },
              fails_with(name(path) + "ppo.seed must not be set"));
  path = edited_preset("  clip_coef: 0.2", "  clip_coef: [1, 2]");
  EXPECT_THAT([&] { distill_pipeline::load_pipeline_config(path); },
              fails_with(name(path) + "ppo.clip_coef"));
  path = edited_preset("  hidden: \\[32, 32\\]", "  hidden: []");
  EXPECT_THAT([&] { distill_pipeline::load_pipeline_config(path); },
              fails_with(name(path) + "bc.hidden must be a non-empty list of integers"));
  path = edited_preset("  hidden: \\[32, 32\\]", "  hidden: [32, 0]");
  EXPECT_THAT(
      [&] { distill_pipeline::load_pipeline_config(path); },
      fails_with(name(path) + "bc.hidden must be a list of integers in [1, 65536] (got '0'"));
  path = edited_preset("  hidden: \\[32, 32\\]", "  hidden: [32]\n  dropout: 0.1");
  EXPECT_THAT([&] { distill_pipeline::load_pipeline_config(path); },
              fails_with(name(path) + "bc.dropout is not a known field"));
  path = edited_preset("  epochs: 2( +# smoke test\n\nddpm:)", "  epochs: 0$1");
  EXPECT_THAT([&] { distill_pipeline::load_pipeline_config(path); },
              fails_with(name(path) + "bc.epochs must be in [1, 2147483647] (got 0)"));
  path = edited_preset("  hidden: \\[32, 32\\]", "  hidden: [32, 32]\n  threads: 0");
  EXPECT_THAT([&] { distill_pipeline::load_pipeline_config(path); },
              fails_with(name(path) + "bc.threads must be in [1, 256] (got 0)"));
  path = edited_preset("  n_emb: 32", "  n_emb: 32\n  threads: many");
  EXPECT_THAT([&] { distill_pipeline::load_pipeline_config(path); },
              fails_with(name(path) + "ddpm.threads must be an integer (got 'many')"));
  path = edited_preset("  n_emb: 32", "  n_emb: 32\n  noise_scale: -1");
  EXPECT_THAT([&] { distill_pipeline::load_pipeline_config(path); },
              fails_with(name(path) + "ddpm.noise_scale must be in [0, 100] (got -1)"));
  path = edited_preset("task: feeding", "task: cooking");
  EXPECT_THAT([&] { distill_pipeline::load_pipeline_config(path); },
              fails_with(name(path) + "task must be one of"));
  path = edited_preset("ddpm:", "ddpm: [");
  EXPECT_THAT([&] { distill_pipeline::load_pipeline_config(path); },
              fails_with(name(path) + "not valid YAML"));
  std::filesystem::remove(path);
  EXPECT_THAT([&] { distill_pipeline::load_pipeline_config(path); },
              fails_with(name(path) + "cannot open the file"));
}

}  // namespace
