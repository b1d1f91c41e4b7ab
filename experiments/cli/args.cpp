#include "experiments/cli/args.h"

#include <algorithm>

#include "core/io/input_error.h"

namespace advol {

Args::Args(const std::vector<std::string>& argv, const std::vector<std::string>& with_value,
           const std::vector<std::string>& flags) {
  auto listed = [](const std::vector<std::string>& list, const std::string& s) {
    return std::find(list.begin(), list.end(), s) != list.end();
  };
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.size() > 1 && a[0] == '-' && !(a.size() > 1 && (isdigit(a[1]) || a[1] == '.'))) {
      std::string name = a, inline_value;
      const bool has_inline = a.find('=') != std::string::npos && a.rfind("--", 0) == 0;
      if (has_inline) { name = a.substr(0, a.find('=')); inline_value = a.substr(a.find('=') + 1); }
      if (listed(with_value, name)) {
        if (has_inline) values_[name].push_back(inline_value);
        else if (i + 1 < argv.size()) values_[name].push_back(argv[++i]);
        else throw InputError("option " + name + " needs a value");
      } else if (listed(flags, name) || name == "--help" || name == "-h") {
        flags_[name == "-h" ? "--help" : name] = true;
      } else {
        throw InputError("unknown option " + name + " (see --help)");
      }
    } else {
      positionals_.push_back(a);
    }
  }
}

std::string Args::value(const std::string& name, const std::string& fallback) const {
  auto it = values_.find(name);
  return it == values_.end() || it->second.empty() ? fallback : it->second.back();
}

std::vector<std::string> Args::values(const std::string& name) const {
  auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

void Args::expect_positionals(size_t min, size_t max, const std::string& usage) const {
  if (positionals_.size() < min || positionals_.size() > max) throw InputError("usage: " + usage);
}

}  // namespace advol
