#include "core/io/surface_reader.h"

#include <cctype>
#include <filesystem>

#include "core/io/input_error.h"
#include "core/io/medit_reader.h"
#include "core/io/read_formats.h"

namespace advol {

const char* surface_extensions() { return ".obj, .off, .stl, .ply, .mesh"; }

TriMesh read_surface(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".obj") return read_obj(path);
  if (ext == ".off") return read_off(path);
  if (ext == ".stl") return read_stl(path);
  if (ext == ".ply") return read_ply(path);
  if (ext == ".mesh") return read_medit_surface(path);
  throw file_error(path, (ext.empty() ? std::string("no file extension") : "unsupported extension '" + ext + "'") +
                             " (surface formats: " + surface_extensions() + ")");
}

}  // namespace advol
