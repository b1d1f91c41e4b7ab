#include "experiments/sweep/cell_id.h"

#include <cstdio>

namespace advol {

std::uint64_t fnv1a64(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string short_hex_hash(const std::string& bytes, int hex_digits) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(fnv1a64(bytes)));
  if (hex_digits < 1) hex_digits = 1;
  if (hex_digits > 16) hex_digits = 16;
  return std::string(buffer, static_cast<size_t>(hex_digits));
}

std::string cell_id(const std::string& model_as_given, const nlohmann::json& resolved_config) {
  // nlohmann::json objects keep their keys sorted, so dump() is canonical for equal values.
  const nlohmann::json key = {{"model", model_as_given}, {"config", resolved_config}};
  return short_hex_hash(key.dump());
}

}  // namespace advol
