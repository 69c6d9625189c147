#pragma once
#include <string>
// Proves the package's third-party dependencies are found and linked (replaced as the package grows).
namespace human_model {
/// Parses URDF text with urdfdom and returns the number of links; throws on a parse failure.
int urdf_link_count_check(const std::string& urdf_text);
}  // namespace human_model
