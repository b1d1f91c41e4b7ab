#pragma once
// Strict reading of a JSON options object: every key must be read, typed and in range, otherwise an
// InputError names the offending key path ("smoother.passes: expected an integer >= 0"). Strategies
// read their own options with it, so a typo in a config fails before a run starts.
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "core/io/input_error.h"

namespace advol {

class JsonOptions {
 public:
  // `path` names the object in messages, e.g. "smoother".
  JsonOptions(const nlohmann::json& object, std::string path);

  double number(const std::string& key, double fallback, double min, double max);
  int integer(const std::string& key, int fallback, int min, int max);
  long long integer64(const std::string& key, long long fallback, long long min, long long max);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  // A nested object (empty object if absent); mark it read.
  nlohmann::json object(const std::string& key);
  // A nested array (empty array if absent); mark it read.
  nlohmann::json array(const std::string& key);
  bool has(const std::string& key) const { return object_.contains(key); }
  // Throws InputError if any key was never read.
  void finish() const;
  const std::string& path() const { return path_; }

 private:
  const nlohmann::json* find(const std::string& key);
  std::string where(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  nlohmann::json object_;
  std::string path_;
  std::set<std::string> read_;
};

}  // namespace advol
