#include "human_model/body_params.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "uniform.hpp"

namespace human_model {

Sex parse_sex(const std::string& text, const std::string& field) {
  if (text == "male") return Sex::kMale;
  if (text == "female") return Sex::kFemale;
  throw std::invalid_argument(field + ": expected 'male' or 'female' (got '" + text + "')");
}

const char* to_string(Sex sex) {
  return sex == Sex::kMale ? "male" : "female";
}

Sex draw_sex(std::mt19937_64& rng) {
  return uniform_index(rng, 2) == 0 ? Sex::kMale : Sex::kFemale;
}

void BodyParams::validate() const {
  const auto check = [](const char* field, double value) {
    if (!(std::isfinite(value) && value > 0.0)) {
      std::ostringstream message;
      message << "BodyParams." << field << ": expected a finite number > 0 (got " << value << ")";
      throw std::invalid_argument(message.str());
    }
  };
  check("radius_scale", radius_scale);
  check("height_scale", height_scale);
}

}  // namespace human_model
