#include "distill_pipeline/pipeline.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "distill_pipeline/stages.hpp"

namespace distill_pipeline {

namespace {

struct Stage {
  std::string name;
  std::function<std::vector<std::string>(const StageContext&)> run;
  std::vector<std::string> resume_state;  // checkpoints an interrupted run continues from
  // The config sections this stage reads itself; empty: not reusable from another run (the
  // report names the run's preset and is cheap to write).
  std::vector<std::string> sections;
  // Fields of those sections that only later stages read ("section.field").
  std::vector<std::string> read_later;
  // The earlier stages whose outputs it reads: it runs again whenever one of them does.
  std::vector<std::string> needs;
};

const std::vector<Stage>& stages() {
  using namespace run_files;
  static const std::vector<Stage> table = {
      {"ppo", run_ppo_stage, {kPpoCheckpoint}, {"task", "seed", "env", "ppo"}, {}, {}},
      {"collect", run_collect_stage, {}, {"collect"}, {}, {"ppo"}},
      {"filter", run_filter_stage, {}, {"filter"}, {}, {"ppo", "collect"}},
      {"bc", run_bc_stage, {kBcCheckpoint}, {"bc"}, {}, {"filter"}},
      {"ddpm",
       run_ddpm_stage,
       {kDdpmCheckpoint, kDdpmLoss},
       {"ddpm"},
       // eval's choice: training does not use them
       {"ddpm.sampler", "ddpm.inference_steps", "ddpm.noise_scale"},
       {"filter"}},
      {"eval", run_eval_stage, {}, {"eval"}, {}, {"ppo", "bc", "ddpm"}},
      {"report", run_report_stage, {}, {}, {}, {"ppo", "collect", "filter", "bc", "ddpm", "eval"}}};
  return table;
}

const Stage& stage_named(const std::string& name) {
  const auto& table = stages();
  const auto found =
      std::find_if(table.begin(), table.end(), [&](const Stage& s) { return s.name == name; });
  if (found == table.end()) throw std::logic_error("pipeline: no stage named '" + name + "'");
  return *found;
}

// True if `stage` reads, directly or through other stages, the outputs of `upstream`.
bool depends_on(const Stage& stage, const std::string& upstream) {
  for (const std::string& need : stage.needs) {
    if (need == upstream || depends_on(stage_named(need), upstream)) return true;
  }
  return false;
}

// The config sections a stage's outputs are a function of: its own and those of every stage it
// depends on, in pipeline order.
std::vector<std::string> input_sections(const Stage& stage) {
  std::vector<std::string> sections;
  for (const Stage& other : stages()) {
    if (&other == &stage || depends_on(stage, other.name)) {
      sections.insert(sections.end(), other.sections.begin(), other.sections.end());
    }
  }
  return sections;
}

// `stage` and every stage that depends on it.
std::vector<std::string> with_dependents(const Stage& stage) {
  std::vector<std::string> names;
  for (const Stage& other : stages()) {
    if (&other == &stage || depends_on(other, stage.name)) names.push_back(other.name);
  }
  return names;
}

// The YAML of `sections` of a canonical config, without the `ignored` "section.field"s.
std::string inputs_yaml(const YAML::Node& config, const std::vector<std::string>& sections,
                        const std::vector<std::string>& ignored) {
  YAML::Node inputs = YAML::Clone(config);
  for (const std::string& field : ignored) {
    const std::size_t dot = field.find('.');
    inputs[field.substr(0, dot)].remove(field.substr(dot + 1));
  }
  std::string out;
  for (const std::string& section : sections) out += YAML::Dump(inputs[section]) + "\n";
  return out;
}

// Copies into `run` the stages finished at `source` whose inputs (the config sections of the
// stage and of every stage it depends on) are this run's: an ablation of one section reruns only
// the stages that read it, directly or through their inputs.
void reuse_stages(const std::filesystem::path& source_root, const PipelineConfig& config,
                  RunDirectory& run, std::ostream& log) {
  const RunDirectory source = RunDirectory::open_existing(source_root);
  const YAML::Node ours = YAML::Load(to_yaml(config));
  const YAML::Node theirs = YAML::Load(to_yaml(load_pipeline_config(source.path("config.yaml"))));
  for (const Stage& stage : stages()) {
    if (stage.sections.empty() || run.finished(stage.name) || !source.finished(stage.name)) {
      continue;
    }
    const std::vector<std::string> inputs = input_sections(stage);
    if (inputs_yaml(ours, inputs, stage.read_later) !=
        inputs_yaml(theirs, inputs, stage.read_later)) {
      continue;
    }
    const auto record = std::find_if(source.stages().begin(), source.stages().end(),
                                     [&](const StageRecord& r) { return r.name == stage.name; });
    std::vector<std::string> outputs;
    for (const auto& [relative, checksum] : record->checksums) {
      std::filesystem::create_directories(run.path(relative).parent_path());
      std::filesystem::copy_file(source.path(relative), run.path(relative),
                                 std::filesystem::copy_options::overwrite_existing);
      outputs.push_back(relative);
    }
    run.invalidate(with_dependents(stage));
    run.mark_finished(stage.name, outputs, record->seconds);
    log << "[" << stage.name << "] reused from " << source_root.string() << std::endl;
  }
}

// Discards what it is given (a null log).
class NullBuffer : public std::streambuf {
 protected:
  int overflow(int c) override { return c; }
};

}  // namespace

std::string env_args_json(const PipelineConfig& config) {
  const assistive_sim::EnvConfig env = env_config(config);
  return nlohmann::json{
      {"env_name", config.task},
      {"type", "assistive_sim"},
      {"env_kwargs",
       {{"max_steps", env.max_steps}, {"terminate_on_success", env.terminate_on_success}}}}
      .dump();
}

const std::vector<std::string>& stage_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const Stage& stage : stages()) out.push_back(stage.name);
    return out;
  }();
  return names;
}

void run_pipeline(const RunRequest& request) {
  if (!request.stop_after_stage.empty()) {
    const auto& names = stage_names();
    if (std::find(names.begin(), names.end(), request.stop_after_stage) == names.end()) {
      throw std::invalid_argument("unknown stage '" + request.stop_after_stage + "'");
    }
  }
  NullBuffer null_buffer;
  std::ostream null_log(&null_buffer);
  std::ostream& log = request.log ? *request.log : null_log;
  RunDirectory run(request.out, to_yaml(request.config), request.overwrite);
  if (!request.reuse_from.empty()) reuse_stages(request.reuse_from, request.config, run, log);
  const StageContext context{request, request.config, run, log};
  std::vector<std::string> ran;  // a stage whose input ran again has new inputs
  for (const Stage& stage : stages()) {
    const bool input_ran = std::any_of(stage.needs.begin(), stage.needs.end(), [&](const auto& n) {
      return std::find(ran.begin(), ran.end(), n) != ran.end();
    });
    if (!input_ran && run.finished(stage.name)) {
      log << "[" << stage.name << "] finished earlier; skipped" << std::endl;
    } else {
      run.invalidate(with_dependents(stage));
      // A checkpoint continues an interrupted stage only if its inputs are the ones it began with.
      if (input_ran) {
        for (const std::string& file : stage.resume_state) std::filesystem::remove(run.path(file));
      }
      ran.push_back(stage.name);
      log << "[" << stage.name << "] starting" << std::endl;
      const auto start = std::chrono::steady_clock::now();
      const std::vector<std::string> outputs = stage.run(context);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      run.mark_finished(stage.name, outputs, seconds);
    }
    if (stage.name == request.stop_after_stage) return;
  }
}

}  // namespace distill_pipeline
