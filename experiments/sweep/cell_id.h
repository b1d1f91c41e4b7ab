#pragma once
// The stable id of a sweep cell: a short hex hash of what defines the run (the model path as the
// sweep file spells it and the fully resolved config), so the same sweep always yields the same ids
// and a re-run can find the cells it has already finished.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace advol {

// FNV-1a, 64 bits: tiny, dependency-free and stable across platforms and compilers.
std::uint64_t fnv1a64(const std::string& bytes);

// The first `hex_digits` (1..16) hex digits of fnv1a64(bytes), lower case.
std::string short_hex_hash(const std::string& bytes, int hex_digits = 12);

// Hash of the canonical dump (sorted keys, shortest round-trip numbers) of {model, config}.
std::string cell_id(const std::string& model_as_given, const nlohmann::json& resolved_config);

}  // namespace advol
