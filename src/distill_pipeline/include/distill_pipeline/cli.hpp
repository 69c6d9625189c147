#pragma once
// The distill_pipeline command line:
// - no arguments: the quick preset on Feeding into runs/quick-feeding;
// - run --task T --preset P [--out DIR] [--seed S] [--config FILE] [--reuse RUN] [--overwrite];
// - report DIR: rewrite and print DIR/eval/report.md;
// - compare RUN_A RUN_B [--policy NAME]... [--json]: the same policies of two runs, paired on
//   their shared evaluation seeds.
// Bad input prints "error: ..." to stderr and returns 2; a failed stage returns 1.
#include <filesystem>
#include <ostream>

namespace distill_pipeline {

/// Runs the command line `argv`; returns the process exit status.
int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

/// Where the shipped presets are: <prefix>/share/distill_pipeline/config next to the installed
/// executable, else the install prefix the package was configured with.
std::filesystem::path default_config_dir();

}  // namespace distill_pipeline
