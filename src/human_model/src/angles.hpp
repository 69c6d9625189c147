#pragma once
// Angle constants for the implementation (the reference states limits and poses in degrees).
namespace human_model {

constexpr double kPi = 3.14159265358979323846;
constexpr double deg(double degrees) { return degrees * kPi / 180.0; }

}  // namespace human_model
