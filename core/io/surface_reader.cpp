#include "core/io/surface_reader.h"

#include "core/io/input_error.h"
#include "core/io/medit_reader.h"
#include "core/io/read_common.h"
#include "core/io/read_formats.h"
#include "core/io/write_common.h"  // lowercase_extension

namespace advol {

const char* surface_extensions() { return ".obj, .off, .stl, .ply, .mesh"; }

namespace {

bool is_surface_extension(const std::string& ext) {
  return ext == ".obj" || ext == ".off" || ext == ".stl" || ext == ".ply" || ext == ".mesh";
}

[[noreturn]] void unsupported(const std::string& path, const std::string& ext) {
  throw file_error(path, (ext.empty() ? std::string("no file extension") : "unsupported extension '" + ext + "'") +
                             " (surface formats: " + surface_extensions() + ")");
}

}  // namespace

TriMesh read_surface(const std::string& path) {
  // The extension is checked before the file is opened, so a wrong name is reported as such.
  const std::string ext = lowercase_extension(path);
  if (!is_surface_extension(ext)) unsupported(path, ext);
  return read_surface_from_bytes(path, read_whole_file(path));
}

TriMesh read_surface_from_bytes(const std::string& name, const std::string& bytes) {
  const std::string ext = lowercase_extension(name);
  if (ext == ".obj") return read_obj_from_bytes(name, bytes);
  if (ext == ".off") return read_off_from_bytes(name, bytes);
  if (ext == ".stl") return read_stl_from_bytes(name, bytes);
  if (ext == ".ply") return read_ply_from_bytes(name, bytes);
  if (ext == ".mesh") return read_medit_surface_from_bytes(name, bytes);
  unsupported(name, ext);
}

}  // namespace advol
