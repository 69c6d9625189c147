#pragma once
// The small environment interface PPO trains on. Anything that can be reset from a seed and
// stepped with a continuous action can implement it; the package knows nothing of robots.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ppo {

/// Per-dimension bounds of an observation or action vector (like gymnasium.spaces.Box).
struct Box {
  std::vector<float> low;   // (n) lower bound per dimension
  std::vector<float> high;  // (n) upper bound per dimension, high[i] >= low[i]

  std::size_t size() const { return low.size(); }
  /// Throws std::invalid_argument naming `what` if sizes differ or a bound is inverted or NaN.
  void validate(const std::string& what) const;
  /// Writes x clipped to the bounds into out (resized to size()).
  void clip(const float* x, std::vector<float>& out) const;
};

/// Named scalars an env reports with a step (e.g. "success", "force_on_human").
/// Kept as a flat list so that clearing and refilling it each step does not allocate.
class Info {
 public:
  void set(const std::string& key, double value);
  std::optional<double> get(const std::string& key) const;
  void clear() { entries_.clear(); }
  const std::vector<std::pair<std::string, double>>& entries() const { return entries_; }

 private:
  std::vector<std::pair<std::string, double>> entries_;
};

/// What one env step produced. Caller-owned and reused from step to step.
struct StepResult {
  std::vector<float> observation;  // (obs_dim) observation after the step
  double reward = 0.0;             // raw reward of the step
  bool terminated = false;         // the task ended (success or failure): no bootstrap
  bool truncated = false;          // cut by a time limit: PPO bootstraps with V(observation)
  Info info;                       // arrives cleared; "success" (0/1) feeds success statistics
};

/// An episodic continuous-control environment.
/// Contract: an episode is a deterministic function of its reset seed and the actions applied,
/// so `reset(seed)` followed by the same actions reproduces it exactly. Checkpoint resume and
/// trajectory collection rely on this.
class Env {
 public:
  virtual ~Env() = default;
  virtual const Box& observation_space() const = 0;
  /// Actions are clipped to these bounds before step() (as gymnasium's ClipAction).
  virtual const Box& action_space() const = 0;
  /// Starts an episode drawn from `seed` alone; writes the first observation (resized to obs_dim).
  virtual void reset(std::uint64_t seed, std::vector<float>& observation) = 0;
  /// Advances one step with `action` (act_dim values inside action_space()).
  virtual void step(const std::vector<float>& action, StepResult& result) = 0;
};

/// Clips `action` to env.action_space() into applied_action, clears result.info and steps the
/// env. Throws std::logic_error if the env writes an observation of the wrong size.
void step_clipped(Env& env, const float* action, std::vector<float>& applied_action,
                  StepResult& result);

/// Makes a fresh env; the vectorised runner calls it once per sub-env.
using EnvFactory = std::function<std::unique_ptr<Env>()>;

}  // namespace ppo
