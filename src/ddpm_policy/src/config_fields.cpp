#include "ddpm_policy/config_fields.hpp"

#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace ddpm_policy {
namespace {

template <class Enum>
std::string enum_name(const std::map<std::string, Enum>& names, Enum value) {
  for (const auto& entry : names) {
    if (entry.second == value) return entry.first;
  }
  return "?";
}

template <class Enum>
Enum parse_enum(const std::map<std::string, Enum>& names, const std::string& text,
                const std::string& where) {
  const auto found = names.find(text);
  if (found != names.end()) return found->second;
  std::string expected;
  for (const auto& entry : names) expected += (expected.empty() ? "" : " or ") + entry.first;
  throw std::invalid_argument(where + " must be " + expected + " (got '" + text + "')");
}

std::string text_of(int value) {
  return std::to_string(value);
}
std::string text_of(std::uint64_t value) {
  return std::to_string(value);
}
std::string text_of(bool value) {
  return value ? "true" : "false";
}
std::string text_of(BetaSchedule value) {
  return enum_name(beta_schedule_names(), value);
}
std::string text_of(SamplerKind value) {
  return enum_name(sampler_names(), value);
}
template <class Real>
std::string text_of_real(Real value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}
std::string text_of(float value) {
  return text_of_real(value);
}
std::string text_of(double value) {
  return text_of_real(value);
}

template <class Number>
void parse_number(const std::string& text, Number& field, const std::string& where) {
  std::istringstream in(text);
  Number value{};
  in >> value;
  if (!in || !in.eof()) {
    throw std::invalid_argument(where + " must be a number (got '" + text + "')");
  }
  field = value;
}

void parse_into(const std::string& text, int& field, const std::string& where) {
  parse_number(text, field, where);
}
void parse_into(const std::string& text, std::uint64_t& field, const std::string& where) {
  parse_number(text, field, where);
}
void parse_into(const std::string& text, float& field, const std::string& where) {
  parse_number(text, field, where);
}
void parse_into(const std::string& text, double& field, const std::string& where) {
  parse_number(text, field, where);
}
void parse_into(const std::string& text, bool& field, const std::string& where) {
  if (text != "true" && text != "false") {
    throw std::invalid_argument(where + " must be true or false (got '" + text + "')");
  }
  field = text == "true";
}
void parse_into(const std::string& text, BetaSchedule& field, const std::string& where) {
  field = parse_enum(beta_schedule_names(), text, where);
}
void parse_into(const std::string& text, SamplerKind& field, const std::string& where) {
  field = parse_enum(sampler_names(), text, where);
}

}  // namespace

const std::map<std::string, BetaSchedule>& beta_schedule_names() {
  static const std::map<std::string, BetaSchedule> names = {
      {"squaredcos_cap_v2", BetaSchedule::kSquaredCosCapV2}, {"linear", BetaSchedule::kLinear}};
  return names;
}

const std::map<std::string, SamplerKind>& sampler_names() {
  static const std::map<std::string, SamplerKind> names = {{"ddpm", SamplerKind::kDdpm},
                                                           {"ddim", SamplerKind::kDdim}};
  return names;
}

std::map<std::string, std::string> config_to_metadata(const Config& config) {
  std::map<std::string, std::string> metadata;
  visit_config_fields(config, [&](const char* name, const auto& field, const char*) {
    metadata["config." + std::string(name)] = text_of(field);
  });
  return metadata;
}

Config config_from_metadata(const std::map<std::string, std::string>& metadata,
                            const std::string& where) {
  Config config;
  visit_config_fields(config, [&](const char* name, auto& field, const char*) {
    const std::string key = "config." + std::string(name);
    const auto found = metadata.find(key);
    if (found == metadata.end()) throw std::invalid_argument(where + ": missing metadata " + key);
    parse_into(found->second, field, where + ": " + key);
  });
  config.validate(where);
  return config;
}

}  // namespace ddpm_policy
