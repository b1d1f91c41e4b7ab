#pragma once
// What changed in a mesh since a moment: a 64-bit fingerprint of every vertex (its position, live or
// not, and the values of the vertex attributes named at construction) and of every tet slot (its
// vertex ids, which of its faces are on M's boundary, alive or not), both following one compact()'s
// renumbering. Operators that the loop runs again and again
// (refinement after every advance) keep one from the end of their last call, so that the next call
// retries only what the rest of the loop changed: a verdict that depends on the stars of some
// vertices stands while none of those stars is stale. A fingerprint that matches by accident
// (2^-64 per item) could only make an operator skip a retry, never make it act on stale data.
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh/tet_mesh.h"

namespace advol {

// True if any of the tet's four vertices is flagged (per-vertex flags such as changed_vertices()).
inline bool any_flagged(const Tet& t, const std::vector<char>& flags) {
  return flags[t[0]] || flags[t[1]] || flags[t[2]] || flags[t[3]];
}

class ChangeSnapshot {
 public:
  explicit ChangeSnapshot(std::vector<std::string> vertex_attributes = {}) : attributes_(std::move(vertex_attributes)) {}

  void take(const TetMesh& mesh);
  bool taken() const { return taken_; }
  void forget();

  // Per vertex, 1 where the vertex changed since take(): its position or attributes, born or died,
  // or a live tet holding it is new or has a face newly on (or off) M's boundary. A vertex that lost
  // a tet and lives on is among them: across a face of its star the lost tet left, there is now a new
  // tet (holding that face) or M's boundary.
  // Follows one compact() since take() (TetMesh::last_renumbering); everything changed if take() was
  // never called or the mesh was compacted more than once since.
  std::vector<char> changed_vertices(const TetMesh& mesh) const;
  // Per vertex, 1 where anything its star holds changed: the vertex itself, or another vertex of a
  // live tet around it (so the tets, their neighbours and every position in the star are as at take()).
  std::vector<char> stale_stars(const TetMesh& mesh) const;
  // The same from changed_vertices()'s answer, for callers that need both.
  static std::vector<char> stale_stars(const TetMesh& mesh, const std::vector<char>& changed);

  // The id that a vertex (tet slot) with id `then` at take() has now: the same, or where the one
  // compact() since moved it; -1 if it was dropped, is out of the mesh's range, or after more than
  // one compact().
  int vertex_now(const TetMesh& mesh, int then) const {
    return id_now(mesh, then, mesh.last_renumbering().vertices, mesh.num_vertices());
  }
  int tet_now(const TetMesh& mesh, int then) const { return id_now(mesh, then, mesh.last_renumbering().tets, mesh.tet_slots()); }

 private:
  int id_now(const TetMesh& mesh, int then, const std::vector<int>& map, int size) const;
  std::vector<const std::vector<double>*> attribute_arrays(const TetMesh& mesh) const;
  std::vector<std::uint64_t> vertex_fingerprints(const TetMesh& mesh) const;  // 0 for dead vertices
  static std::uint64_t tet_fingerprint(const Tet& vertices, const Tet& neighbours);  // never 0

  std::vector<std::string> attributes_;
  bool taken_ = false;
  std::uint64_t compactions_ = 0;  // mesh.last_renumbering().count at take()
  std::vector<std::uint64_t> tet_prints_, vertex_prints_;
};

}  // namespace advol
