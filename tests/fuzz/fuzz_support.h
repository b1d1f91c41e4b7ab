#pragma once
// What every fuzz target shares: the bytes as a string, and the rule that a bad input may only end in
// an advol::InputError. Anything else that escapes (std::logic_error, std::bad_alloc, ...) is a bug:
// it is left to reach std::terminate, which libFuzzer reports as a crash with the input saved.
#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "core/io/input_error.h"
#include "core/mesh/tri_mesh.h"
#include "core/validate/surface_check.h"

namespace advol::fuzz {

inline std::string bytes_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

template <class Body>
int expect_only_input_errors(Body&& body) {
  try {
    body();
  } catch (const InputError&) {
    // The documented answer to a bad file.
  }
  return 0;
}

// What `advol check` and `advol mesh` do next with a surface that was read: validate it.
inline void validate(const TriMesh& mesh) {
  const SurfaceReport report = check_surface(mesh);
  (void)to_json(report);
}

}  // namespace advol::fuzz
