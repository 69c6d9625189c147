#pragma once
// Reverse-mode autograd: the graph node type and the grad-mode switch (`NoGradGuard`).

#include <memory>
#include <vector>

namespace nn_core {

struct TensorImpl;

/// One recorded operation. It keeps its inputs alive and, given the gradient of its output, adds
/// the gradients of its inputs (into inputs that require grad). Ops create these; users never do.
class Node {
 public:
  virtual ~Node() = default;
  /// `output.grad` holds d(loss)/d(output); accumulate into the inputs' grads.
  virtual void backward(TensorImpl& output) = 0;

  std::vector<std::shared_ptr<TensorImpl>> inputs;
};

/// True unless a NoGradGuard is alive on this thread.
bool grad_mode_enabled();

/// While alive, ops on this thread record nothing and their results do not require grad
/// (the `torch::NoGradGuard` of the PyTorch C++ frontend). Guards nest.
class NoGradGuard {
 public:
  NoGradGuard();
  ~NoGradGuard();
  NoGradGuard(const NoGradGuard&) = delete;
  NoGradGuard& operator=(const NoGradGuard&) = delete;

 private:
  bool previous_;
};

}  // namespace nn_core
