#pragma once
// The field check behind the package's validate() functions (private to the package).
#include <sstream>
#include <stdexcept>
#include <string>

namespace ddpm_policy::detail {

/// Throws std::invalid_argument "WHERE: FIELD must be EXPECTED (got GOT)" unless `ok`.
template <typename T>
void require_field(bool ok, const std::string& where, const char* field,
                   const std::string& expected, const T& got) {
  if (ok) return;
  std::ostringstream message;
  message << where << ": " << field << " must be " << expected << " (got " << got << ")";
  throw std::invalid_argument(message.str());
}

}  // namespace ddpm_policy::detail
