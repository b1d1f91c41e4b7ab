#pragma once
// Helpers shared by the tests: where the shared models are, temporary folders, running the tool.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace advol::test {

inline std::string shared_data() {
  const char* env = std::getenv("ADVOL_SHARED_DATA");
  return env ? env : ADVOL_SHARED_DATA_DEFAULT;
}
inline std::string mesh_path(const std::string& name) { return shared_data() + "/meshes/" + name; }
inline std::string source_path(const std::string& rel) { return std::string(ADVOL_SOURCE_DIR) + "/" + rel; }

// The whole file as bytes ("" if it cannot be opened).
inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh empty folder under the system temp dir, removed when the object dies.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "advol-test-XXXXXX").string();
    path_ = ::mkdtemp(tmpl.data());
  }
  ~TempDir() { std::error_code ec; std::filesystem::remove_all(path_, ec); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }
 private:
  std::filesystem::path path_;
};

// Runs build/advol with the given arguments (shell-quoted by the caller); returns its exit code.
// stdout and stderr go to `output_file` when it is not empty.
inline int run_advol(const std::string& args, const std::string& output_file = "") {
  std::string cmd = std::string(ADVOL_BINARY) + " " + args;
  if (!output_file.empty()) cmd += " > '" + output_file + "' 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

}  // namespace advol::test
