#pragma once
// Proves the package links assistive_sim (replaced as the package grows).
namespace eval {
/// Returns assistive_sim's FCL sphere distance check, seen through the eval library.
double assistive_sim_link_check();
}  // namespace eval
