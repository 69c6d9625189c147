#include "nn_core/autograd.hpp"

namespace nn_core {

namespace {
thread_local bool grad_mode = true;
}

bool grad_mode_enabled() {
  return grad_mode;
}

NoGradGuard::NoGradGuard() : previous_(grad_mode) {
  grad_mode = false;
}

NoGradGuard::~NoGradGuard() {
  grad_mode = previous_;
}

}  // namespace nn_core
