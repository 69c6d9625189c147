#include "nn_core/generator.hpp"

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace nn_core {

namespace {
uint64_t splitmix64(uint64_t& x) {
  uint64_t z = (x += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
constexpr const char* kStateTag = "xoshiro256**";

uint64_t rotl(uint64_t x, int k) {
  return (x << k) | (x >> (64 - k));
}
}  // namespace

Generator::Generator(uint64_t seed) {
  for (uint64_t& s : state_) s = splitmix64(seed);
}

uint64_t Generator::next_u64() {
  const uint64_t result = rotl(state_[1] * 5, 7) * 9;
  const uint64_t t = state_[1] << 17;
  state_[2] ^= state_[0];
  state_[3] ^= state_[1];
  state_[1] ^= state_[2];
  state_[0] ^= state_[3];
  state_[2] ^= t;
  state_[3] = rotl(state_[3], 45);
  return result;
}

float Generator::uniform() {
  return static_cast<float>(next_u64() >> 40) * 0x1.0p-24f;
}

void Generator::fill_uniform(float* out, int64_t count) {
  for (int64_t i = 0; i < count; ++i) out[i] = uniform();
}

double Generator::uniform_double() {
  return static_cast<double>(next_u64() >> 11) * 0x1.0p-53;
}

float Generator::normal() {
  if (has_spare_normal_) {
    has_spare_normal_ = false;
    return spare_normal_;
  }
  const double u1 = 1.0 - uniform_double();  // in (0, 1], so log is finite
  const double u2 = uniform_double();
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * M_PI * u2;
  spare_normal_ = static_cast<float>(radius * std::sin(angle));
  has_spare_normal_ = true;
  return static_cast<float>(radius * std::cos(angle));
}

uint64_t Generator::below(uint64_t bound) {
  if (bound == 0) throw std::invalid_argument("Generator::below: bound must be > 0, got 0");
  // Rejection sampling removes the modulo bias.
  const uint64_t limit = UINT64_MAX - UINT64_MAX % bound;
  uint64_t x;
  do {
    x = next_u64();
  } while (x >= limit);
  return x % bound;
}

std::string Generator::state() const {
  // "xoshiro256** s0 s1 s2 s3 n" in hex; n is the cached normal's bit pattern, or "-" if none.
  uint32_t spare_bits = 0;
  std::memcpy(&spare_bits, &spare_normal_, sizeof spare_bits);
  char text[128];
  std::snprintf(text, sizeof text, "%s %016" PRIx64 " %016" PRIx64 " %016" PRIx64 " %016" PRIx64,
                kStateTag, state_[0], state_[1], state_[2], state_[3]);
  std::string result(text);
  if (has_spare_normal_) {
    std::snprintf(text, sizeof text, " %08" PRIx32, spare_bits);
    result += text;
  } else {
    result += " -";
  }
  return result;
}

void Generator::set_state(const std::string& state) {
  const auto fail = [&state]() {
    return std::invalid_argument("Generator::set_state: expected '" + std::string(kStateTag) +
                                 " <4 nonzero hex words> <hex float bits or ->', got '" + state +
                                 "'");
  };
  char tag[16] = {};
  uint64_t words[4] = {};
  char spare[16] = {};
  int consumed = 0;
  if (std::sscanf(state.c_str(), "%15s %" SCNx64 " %" SCNx64 " %" SCNx64 " %" SCNx64 " %15s%n", tag,
                  &words[0], &words[1], &words[2], &words[3], spare, &consumed) != 6 ||
      static_cast<size_t>(consumed) != state.size() || std::strcmp(tag, kStateTag) != 0 ||
      (words[0] | words[1] | words[2] | words[3]) == 0) {
    throw fail();
  }
  bool has_spare = false;
  float spare_value = 0.0f;
  if (std::strcmp(spare, "-") != 0) {
    char* end = nullptr;
    const unsigned long bits = std::strtoul(spare, &end, 16);
    if (*end != '\0' || std::strlen(spare) != 8) throw fail();
    const auto bits32 = static_cast<uint32_t>(bits);
    std::memcpy(&spare_value, &bits32, sizeof spare_value);
    has_spare = true;
  }
  std::memcpy(state_, words, sizeof state_);
  has_spare_normal_ = has_spare;
  spare_normal_ = spare_value;
}

}  // namespace nn_core
