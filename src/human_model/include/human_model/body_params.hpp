#pragma once
// The three numbers that choose a body: sex and the two scales of Assistive Gym's config.ini.
#include <random>
#include <string>

namespace human_model {

enum class Sex { kMale, kFemale };

/// Parses "male" or "female"; throws std::invalid_argument naming `field` otherwise.
Sex parse_sex(const std::string& text, const std::string& field = "sex");
/// "male" or "female".
const char* to_string(Sex sex);
/// Male or female with probability 1/2 each, as Assistive Gym's gender='random'.
Sex draw_sex(std::mt19937_64& rng);

struct BodyParams {
  Sex sex = Sex::kMale;
  double radius_scale = 1.0;  // Assistive Gym config.ini human_male/human_female radius_scale
  double height_scale = 1.0;  // Assistive Gym config.ini height_scale

  /// Throws std::invalid_argument unless both scales are finite and > 0.
  void validate() const;
};

}  // namespace human_model
