#include "nn_core/optimizer.hpp"

#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace nn_core {

namespace {
std::string exact(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

double parse_number(const Metadata& metadata, const std::string& key) {
  const auto it = metadata.find(key);
  if (it == metadata.end()) {
    throw std::invalid_argument("Optimizer::load_state_dict: missing metadata '" + key + "'");
  }
  try {
    size_t used = 0;
    const double v = std::stod(it->second, &used);
    if (used != it->second.size()) throw std::invalid_argument("trailing characters");
    return v;
  } catch (const std::exception&) {
    throw std::invalid_argument("Optimizer::load_state_dict: metadata '" + key +
                                "' is not a number (got '" + it->second + "')");
  }
}
}  // namespace

Optimizer::Optimizer(const std::vector<ParamGroup>& groups, double default_lr,
                     double default_weight_decay, std::vector<std::string> buffer_names,
                     const char* name)
    : buffer_names_(std::move(buffer_names)), name_(name) {
  size_t count = 0;
  for (size_t g = 0; g < groups.size(); ++g) {
    const ParamGroup& spec = groups[g];
    const double lr = spec.lr.value_or(default_lr);
    const double wd = spec.weight_decay.value_or(default_weight_decay);
    if (!(lr >= 0.0) || !(wd >= 0.0)) {
      throw std::invalid_argument(std::string(name_) + ": group " + std::to_string(g) +
                                  ": lr and weight_decay must be >= 0, got " + exact(lr) + " and " +
                                  exact(wd));
    }
    for (const Tensor& p : spec.params) {
      if (!p.defined() || !p.is_leaf()) {
        throw std::invalid_argument(std::string(name_) + ": group " + std::to_string(g) +
                                    ": parameters must be defined leaf tensors");
      }
    }
    groups_.push_back(Group{spec.params, lr, lr, wd});
    count += spec.params.size();
  }
  states_.resize(count);
}

void Optimizer::zero_grad() {
  for (Group& group : groups_) {
    for (Tensor& p : group.params) p.zero_grad();
  }
}

void Optimizer::set_lr(double lr) {
  for (Group& group : groups_) group.lr = lr;
}

Optimizer::ParamState& Optimizer::state_for(size_t flat_index, int64_t numel) {
  ParamState& state = states_[flat_index];
  if (state.buffers.size() != buffer_names_.size()) {
    state.buffers.assign(buffer_names_.size(), FloatBuffer(static_cast<size_t>(numel), 0.0f));
  }
  return state;
}

Checkpoint Optimizer::state_dict() const {
  Checkpoint checkpoint;
  checkpoint.metadata["optimizer"] = name_;
  for (size_t g = 0; g < groups_.size(); ++g) {
    checkpoint.metadata["group." + std::to_string(g) + ".lr"] = exact(groups_[g].lr);
  }
  size_t k = 0;
  for (const Group& group : groups_) {
    for (const Tensor& p : group.params) {
      const ParamState& state = states_[k];
      const std::string prefix = "state." + std::to_string(k);
      checkpoint.metadata[prefix + ".step"] = std::to_string(state.step);
      for (size_t b = 0; b < state.buffers.size(); ++b) {
        Tensor t = Tensor::empty(p.shape());
        std::memcpy(t.data(), state.buffers[b].data(), sizeof(float) * state.buffers[b].size());
        checkpoint.tensors.emplace(prefix + "." + buffer_names_[b], t);
      }
      ++k;
    }
  }
  return checkpoint;
}

void Optimizer::load_state_dict(const Checkpoint& checkpoint) {
  const std::string where = "Optimizer::load_state_dict: ";
  const auto kind = checkpoint.metadata.find("optimizer");
  if (kind == checkpoint.metadata.end() || kind->second != name_) {
    throw std::invalid_argument(where + "metadata 'optimizer' expected '" + name_ + "', got '" +
                                (kind == checkpoint.metadata.end() ? "" : kind->second) + "'");
  }
  std::vector<ParamState> loaded(states_.size());
  std::vector<double> lrs;
  for (size_t g = 0; g < groups_.size(); ++g) {
    lrs.push_back(parse_number(checkpoint.metadata, "group." + std::to_string(g) + ".lr"));
  }
  size_t k = 0;
  size_t tensors_used = 0;
  for (const Group& group : groups_) {
    for (const Tensor& p : group.params) {
      const std::string prefix = "state." + std::to_string(k);
      loaded[k].step = static_cast<int64_t>(parse_number(checkpoint.metadata, prefix + ".step"));
      for (const std::string& buffer : buffer_names_) {
        const auto it = checkpoint.tensors.find(prefix + "." + buffer);
        if (it == checkpoint.tensors.end()) {
          if (loaded[k].step == 0) continue;  // never stepped: no buffers saved
          throw std::invalid_argument(where + "missing tensor '" + prefix + "." + buffer + "'");
        }
        if (it->second.shape() != p.shape()) {
          throw std::invalid_argument(where + "'" + it->first + "': expected shape " +
                                      p.shape().str() + ", got " + it->second.shape().str());
        }
        loaded[k].buffers.emplace_back(it->second.data(), it->second.data() + it->second.numel());
        ++tensors_used;
      }
      if (!loaded[k].buffers.empty() && loaded[k].buffers.size() != buffer_names_.size()) {
        throw std::invalid_argument(where + "incomplete buffers for '" + prefix + "'");
      }
      ++k;
    }
  }
  if (tensors_used != checkpoint.tensors.size()) {
    throw std::invalid_argument(where + "checkpoint has " +
                                std::to_string(checkpoint.tensors.size()) +
                                " tensors, this optimiser uses " + std::to_string(tensors_used));
  }
  states_ = std::move(loaded);
  for (size_t g = 0; g < groups_.size(); ++g) groups_[g].lr = lrs[g];
}

}  // namespace nn_core
