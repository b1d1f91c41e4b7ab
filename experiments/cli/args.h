#pragma once
// A small command-line parser: positionals, `--flag`, `--key value` (repeatable), and --help.
#include <map>
#include <string>
#include <vector>

namespace advol {

class Args {
 public:
  // `with_value` lists the options that take a value; any other `--x` is a boolean flag.
  // Unknown options are an InputError naming them.
  Args(const std::vector<std::string>& argv, const std::vector<std::string>& with_value,
       const std::vector<std::string>& flags);

  const std::vector<std::string>& positionals() const { return positionals_; }
  bool flag(const std::string& name) const { return flags_.count(name) != 0; }
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  // Last value of the option, or `fallback`.
  std::string value(const std::string& name, const std::string& fallback = "") const;
  std::vector<std::string> values(const std::string& name) const;
  // Throws InputError unless there are between min and max positionals.
  void expect_positionals(size_t min, size_t max, const std::string& usage) const;

 private:
  std::vector<std::string> positionals_;
  std::map<std::string, std::vector<std::string>> values_;
  std::map<std::string, bool> flags_;
};

}  // namespace advol
