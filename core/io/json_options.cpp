#include "core/io/json_options.h"

#include <cmath>
#include <sstream>

namespace advol {
namespace {

std::string range_text(double min, double max) {
  std::ostringstream s;
  s << "in [" << min << ", " << max << "]";
  return s.str();
}

}  // namespace

JsonOptions::JsonOptions(const nlohmann::json& object, std::string path) : object_(object), path_(std::move(path)) {
  if (object_.is_null()) object_ = nlohmann::json::object();
  if (!object_.is_object()) throw InputError((path_.empty() ? "config" : path_) + ": expected a JSON object");
}

const nlohmann::json* JsonOptions::find(const std::string& key) {
  read_.insert(key);
  auto it = object_.find(key);
  return it == object_.end() ? nullptr : &*it;
}

double JsonOptions::number(const std::string& key, double fallback, double min, double max) {
  const auto* v = find(key);
  if (!v) return fallback;
  if (!v->is_number()) throw InputError(where(key) + ": expected a number");
  const double x = v->get<double>();
  if (!std::isfinite(x) || x < min || x > max) throw InputError(where(key) + ": " + std::to_string(x) + " is not " + range_text(min, max));
  return x;
}

long long JsonOptions::integer64(const std::string& key, long long fallback, long long min, long long max) {
  const auto* v = find(key);
  if (!v) return fallback;
  if (!v->is_number_integer()) throw InputError(where(key) + ": expected an integer");
  // An unsigned value beyond long long would wrap to a negative number in get<long long>().
  if (v->is_number_unsigned() && (max < 0 || v->get<unsigned long long>() > static_cast<unsigned long long>(max)))
    throw InputError(where(key) + ": " + v->dump() + " is not " + range_text(double(min), double(max)));
  const long long x = v->get<long long>();
  if (x < min || x > max) throw InputError(where(key) + ": " + std::to_string(x) + " is not " + range_text(double(min), double(max)));
  return x;
}

int JsonOptions::integer(const std::string& key, int fallback, int min, int max) {
  return static_cast<int>(integer64(key, fallback, min, max));
}

bool JsonOptions::boolean(const std::string& key, bool fallback) {
  const auto* v = find(key);
  if (!v) return fallback;
  if (!v->is_boolean()) throw InputError(where(key) + ": expected true or false");
  return v->get<bool>();
}

std::string JsonOptions::string(const std::string& key, const std::string& fallback) {
  const auto* v = find(key);
  if (!v) return fallback;
  if (!v->is_string()) throw InputError(where(key) + ": expected a string");
  return v->get<std::string>();
}

nlohmann::json JsonOptions::object(const std::string& key) {
  const auto* v = find(key);
  if (!v) return nlohmann::json::object();
  if (!v->is_object()) throw InputError(where(key) + ": expected a JSON object");
  return *v;
}

nlohmann::json JsonOptions::array(const std::string& key) {
  const auto* v = find(key);
  if (!v) return nlohmann::json::array();
  if (!v->is_array()) throw InputError(where(key) + ": expected a JSON array");
  return *v;
}

void JsonOptions::finish() const {
  for (auto it = object_.begin(); it != object_.end(); ++it)
    if (!read_.count(it.key())) throw InputError(where(it.key()) + ": unknown key");
}

}  // namespace advol
