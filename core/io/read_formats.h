#pragma once
// One reader per surface format. read_surface() (surface_reader.h) picks one by extension; these are
// public so a caller can force a format. Each returns a triangle mesh (polygons fan-triangulated)
// that passed check_read_surface(), or throws InputError "path: problem".
// The *_from_bytes versions parse bytes already in memory (the fuzzers use them); `name` stands for the
// file in messages. The path versions read the whole file and call them.
#include <string>

#include "core/mesh/tri_mesh.h"

namespace advol {

// Wavefront OBJ: v and f (v, v/vt, v//vn, v/vt/vn corners; negative = relative); other statements
// that carry no geometry (vn, vt, o, g, s, usemtl, mtllib, l, ...) are ignored.
TriMesh read_obj(const std::string& path);
// OFF, COFF, NOFF, CNOFF, STOFF (ASCII); per-vertex and per-face extras are ignored.
TriMesh read_off(const std::string& path);
// STL, ASCII or binary (binary iff the size is 84 + 50 * count); equal coordinates are welded.
TriMesh read_stl(const std::string& path);
// PLY ascii, binary_little_endian or binary_big_endian; vertex x,y,z and face vertex_indices.
TriMesh read_ply(const std::string& path);

TriMesh read_obj_from_bytes(const std::string& name, const std::string& bytes);
TriMesh read_off_from_bytes(const std::string& name, const std::string& bytes);
TriMesh read_stl_from_bytes(const std::string& name, const std::string& bytes);
TriMesh read_ply_from_bytes(const std::string& name, const std::string& bytes);

}  // namespace advol
