#pragma once
// Proves the package links every package it composes (replaced as the package grows).
namespace distill_pipeline {
/// Sum of the link checks of nn_core (91), ppo (91), ddpm_policy (91) and eval (1).
double workspace_link_check();
}  // namespace distill_pipeline
