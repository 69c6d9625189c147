#include "ppo/env.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ppo {

void Box::validate(const std::string& what) const {
  if (low.size() != high.size())
    throw std::invalid_argument(what + ": low has " + std::to_string(low.size()) +
                                " values but high has " + std::to_string(high.size()));
  if (low.empty()) throw std::invalid_argument(what + ": must have at least one dimension");
  for (std::size_t i = 0; i < low.size(); ++i)
    if (std::isnan(low[i]) || std::isnan(high[i]) || high[i] < low[i])
      throw std::invalid_argument(what + ": dimension " + std::to_string(i) +
                                  " needs low <= high (got low " + std::to_string(low[i]) +
                                  ", high " + std::to_string(high[i]) + ")");
}

void Box::clip(const float* x, std::vector<float>& out) const {
  out.resize(low.size());
  for (std::size_t i = 0; i < low.size(); ++i) out[i] = std::min(std::max(x[i], low[i]), high[i]);
}

void Info::set(const std::string& key, double value) {
  for (auto& entry : entries_)
    if (entry.first == key) {
      entry.second = value;
      return;
    }
  entries_.emplace_back(key, value);
}

std::optional<double> Info::get(const std::string& key) const {
  for (const auto& entry : entries_)
    if (entry.first == key) return entry.second;
  return std::nullopt;
}

void step_clipped(Env& env, const float* action, std::vector<float>& applied_action,
                  StepResult& result) {
  env.action_space().clip(action, applied_action);
  result.info.clear();
  env.step(applied_action, result);
  if (result.observation.size() != env.observation_space().size())
    throw std::logic_error("env step() wrote " + std::to_string(result.observation.size()) +
                           " observation values, its observation space has " +
                           std::to_string(env.observation_space().size()));
}

}  // namespace ppo
