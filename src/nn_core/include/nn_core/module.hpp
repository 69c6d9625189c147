#pragma once
// The module base class: owns named parameters, buffers and child modules (torch::nn::Module).

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "nn_core/generator.hpp"
#include "nn_core/state_dict.hpp"
#include "nn_core/tensor.hpp"

namespace nn_core {

/// A network part with named parameters. Children register under a name, so a parameter's full
/// name is the dotted path ("decoder.layers.0.self_attn.in_proj_weight"), as in PyTorch.
/// Modules are held by std::shared_ptr and are not copyable.
class Module {
 public:
  virtual ~Module() = default;
  Module(const Module&) = delete;
  Module& operator=(const Module&) = delete;

  /// All parameters, depth-first in registration order.
  std::vector<Tensor> parameters() const;
  std::vector<std::pair<std::string, Tensor>> named_parameters() const;
  /// Buffers: state saved with the module but not trained (e.g. running statistics).
  std::vector<std::pair<std::string, Tensor>> named_buffers() const;
  std::vector<std::pair<std::string, std::shared_ptr<Module>>> named_children() const {
    return children_;
  }

  /// Handles to the live parameters and buffers by full name (no copy).
  StateDict state_dict() const;
  /// Copies values in. Throws std::invalid_argument naming every missing or unexpected key and
  /// any shape mismatch (expected vs got); on error nothing is modified.
  void load_state_dict(const StateDict& state);

  /// State that is not a tensor but that an exact resume needs: the generators of dropout
  /// modules and attention dropout, by full name ("decoder.layers.0.dropout1.generator"), as
  /// Generator::state() text (PyTorch keeps such state in get_extra_state).
  Metadata extra_state() const;
  /// Restores what extra_state() returned for the same architecture. Throws
  /// std::invalid_argument naming every missing, unexpected or malformed entry; on error nothing
  /// is modified.
  void load_extra_state(const Metadata& state);

  /// Drops the gradients of all parameters.
  void zero_grad();
  /// Switches training mode (dropout active) for this module and all children.
  void train(bool on = true);
  void eval() { train(false); }
  bool is_training() const { return training_; }

 protected:
  Module() = default;
  /// Registers a parameter (marks it requires_grad) and returns the handle.
  Tensor register_parameter(const std::string& name, Tensor tensor);
  Tensor register_buffer(const std::string& name, Tensor tensor);
  /// Makes a generator the module owns part of extra_state(); it must live as long as the module.
  void register_generator(const std::string& name, Generator* generator);
  template <class M>
  std::shared_ptr<M> register_module(const std::string& name, std::shared_ptr<M> module) {
    children_.emplace_back(name, module);
    return module;
  }

 private:
  void collect(const std::string& prefix, bool buffers,
               std::vector<std::pair<std::string, Tensor>>& out) const;
  void collect_generators(const std::string& prefix,
                          std::vector<std::pair<std::string, Generator*>>& out) const;

  std::vector<std::pair<std::string, Tensor>> parameters_;
  std::vector<std::pair<std::string, Tensor>> buffers_;
  std::vector<std::pair<std::string, std::shared_ptr<Module>>> children_;
  std::vector<std::pair<std::string, Generator*>> generators_;
  bool training_ = true;
};

/// A module with one input and one output; what Sequential chains.
class UnaryModule : public Module {
 public:
  virtual Tensor forward(const Tensor& input) = 0;
  Tensor operator()(const Tensor& input) { return forward(input); }
};

}  // namespace nn_core
