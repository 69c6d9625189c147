#include "human_model/dependency_check.hpp"

#include <stdexcept>
#include <urdf_parser/urdf_parser.h>

namespace human_model {
int urdf_link_count_check(const std::string& urdf_text) {
  const auto model = urdf::parseURDF(urdf_text);
  if (!model) throw std::invalid_argument("urdf_link_count_check: URDF text does not parse");
  return static_cast<int>(model->links_.size());
}
}  // namespace human_model
