#pragma once
// What every local operator returns: whether it changed the mesh, and if so which tet slots and
// which new vertex it produced. A refused operator leaves the mesh exactly as it was.
#include <vector>

namespace advol {

enum class OpRefusal {
  kNone,                 // applied
  kBadInput,             // vertex ids out of range, repeated ids, dead tet, bad local index
  kNoSuchElement,        // the edge or face does not exist in the mesh
  kWrongConfiguration,   // e.g. wrong number of tets around the edge, boundary vs interior, link
  kWouldInvert,          // a new tet would have orient3d <= 0
  kNotCoplanar,          // flip 2-2 on boundary faces that are not coplanar
  kWouldDuplicate,       // the new edge or face already exists elsewhere in the mesh
};

const char* to_string(OpRefusal r);

struct OpResult {
  bool applied = false;
  OpRefusal refusal = OpRefusal::kNone;
  std::vector<int> new_tets;  // slots of the new tets (old slots are reused first)
  int new_vertex = -1;        // edge split only

  explicit operator bool() const { return applied; }
  static OpResult refused(OpRefusal why) {
    OpResult r;
    r.refusal = why;
    return r;
  }
};

}  // namespace advol
