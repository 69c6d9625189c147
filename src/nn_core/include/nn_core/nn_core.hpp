#pragma once
// nn_core: float32 tensors on Eigen with reverse-mode autograd, layers, optimisers and
// safetensors checkpoints. Include this header for everything, or the one-concept headers below.

// ---- Tensors and autograd ---------------------------------------------------------------------
#include "nn_core/autograd.hpp"
#include "nn_core/generator.hpp"
#include "nn_core/shape.hpp"
#include "nn_core/tensor.hpp"
#include "nn_core/threads.hpp"

// ---- Ops ----------------------------------------------------------------------------------------
#include "nn_core/arithmetic.hpp"
#include "nn_core/attention.hpp"
#include "nn_core/elementwise.hpp"
#include "nn_core/embedding.hpp"
#include "nn_core/matmul.hpp"
#include "nn_core/reduction.hpp"
#include "nn_core/shape_ops.hpp"
#include "nn_core/softmax.hpp"

// ---- Losses and distributions ------------------------------------------------------------------
#include "nn_core/distributions.hpp"
#include "nn_core/loss.hpp"

// ---- Modules ------------------------------------------------------------------------------------
#include "nn_core/activations.hpp"
#include "nn_core/dropout.hpp"
#include "nn_core/init.hpp"
#include "nn_core/layer_norm.hpp"
#include "nn_core/linear.hpp"
#include "nn_core/module.hpp"
#include "nn_core/multihead_attention.hpp"
#include "nn_core/sequential.hpp"
#include "nn_core/transformer.hpp"

// ---- Optimisation -------------------------------------------------------------------------------
#include "nn_core/adam.hpp"
#include "nn_core/clip_grad.hpp"
#include "nn_core/ema.hpp"
#include "nn_core/lr_schedule.hpp"
#include "nn_core/optimizer.hpp"
#include "nn_core/sgd.hpp"

// ---- Checkpoints --------------------------------------------------------------------------------
#include "nn_core/safetensors.hpp"
#include "nn_core/state_dict.hpp"
