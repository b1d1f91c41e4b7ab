#include "experiments/tables/repo_files.h"

#include <cstdlib>
#include <string>

namespace advol {

std::string repo_root() {
  if (const char* env = std::getenv("ADVOL_SOURCE_DIR"); env && *env) return env;
  // CMake compiles with absolute source paths, so __FILE__ is /.../experiments/tables/repo_files.cpp.
  const std::string self = __FILE__;
  const std::string tail = "experiments/tables/repo_files.cpp";
  if (self.size() > tail.size() && self.compare(self.size() - tail.size(), tail.size(), tail) == 0)
    return self.substr(0, self.size() - tail.size() - 1);
  return ".";
}

std::string repo_file(const std::string& relative) { return repo_root() + "/" + relative; }

}  // namespace advol
