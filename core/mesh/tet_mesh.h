#pragma once
// The tetrahedral mesh M: index arrays, a face-neighbour table and one incident tet per vertex
// (see ../shared/design/ARCHITECTURE.md). Deleted tets are tombstoned and removed by compact().
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry/vec3.h"
#include "core/mesh/attributes.h"
#include "core/mesh/tri_mesh.h"

namespace advol {

using Tet = std::array<int, 4>;
constexpr int kNoTet = -1;  // neighbour across a boundary face; vertex without tets

// Local face i is the face opposite local vertex i, ordered so its normal points out of the tet
// when the tet is positively oriented (orient3d(v0,v1,v2,v3) > 0).
inline constexpr int kTetFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
// The six edges of a tet as pairs of local vertices.
inline constexpr int kTetEdge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

struct BoundaryFace {
  int tet;
  int local;  // face opposite this local vertex
};

struct InvariantReport {
  bool ok = true;
  std::vector<std::string> problems;  // first few problems, human-readable
  long euler_volume = 0;              // V - E + F - T over referenced elements
  long euler_boundary = 0;            // V - E + F of the boundary surface
  void fail(std::string what);
};

class TetMesh {
 public:
  std::vector<Vec3> positions;
  std::vector<Tet> tets;
  std::vector<Tet> neighbours;  // neighbours[t][i]: tet across local face i, or kNoTet
  std::vector<char> tet_alive;
  std::vector<int> vertex_tet;  // one live tet containing the vertex, or kNoTet
  AttributeStore vertex_attributes;
  AttributeStore tet_attributes;  // indexed by tet slot (dead slots included until compact())

  int num_vertices() const { return static_cast<int>(positions.size()); }
  int tet_slots() const { return static_cast<int>(tets.size()); }
  int num_live_tets() const;
  std::vector<int> live_tets() const;  // the live slots, ascending
  bool alive(int t) const { return tet_alive[t] != 0; }

  int add_vertex(const Vec3& p);
  // Adds a tet without touching adjacency; call rebuild_adjacency() after a batch of these.
  int add_tet(const Tet& t);
  void rebuild_adjacency();

  // The workhorse of every local operator: kills `old_tets` and inserts `new_tets`, which must fill
  // the same region. Faces the cavity shares with other tets must reappear exactly; faces on M's
  // boundary may be re-triangulated (boundary edge split, 2-2 flip): a new face that matches nothing
  // becomes a boundary face. Adjacency and vertex_tet are patched locally; the slots of the old tets
  // are reused. Returns the slots of the new tets, in order.
  // Throws std::logic_error if an interior cavity face is left uncovered. The caller checks geometry
  // (orientation, and that re-triangulated boundary faces cover the same surface).
  std::vector<int> replace_tets(const std::vector<int>& old_tets, const std::vector<Tet>& new_tets);

  std::array<int, 3> face_vertices(int t, int local) const {
    const Tet& v = tets[t];
    return {v[kTetFace[local][0]], v[kTetFace[local][1]], v[kTetFace[local][2]]};
  }
  // Local index (0..3) of vertex v in tet t, or -1.
  int local_index(int t, int v) const;
  bool is_boundary_face(int t, int local) const { return neighbours[t][local] == kNoTet; }

  std::vector<BoundaryFace> boundary_faces() const;
  // 1 for every vertex on a boundary face, 0 otherwise (indexed by vertex id): one pass over the tets,
  // for callers that ask about many vertices (is_boundary_vertex walks one star).
  std::vector<char> boundary_vertex_flags() const;
  // Live tets around vertex v, found by walking the neighbour table from vertex_tet[v].
  std::vector<int> vertex_star(int v) const;
  // The same into `star` (cleared first), for loops over every vertex that reuse one buffer.
  void vertex_star(int v, std::vector<int>& star) const;
  // Live tets containing both a and b (the shell of edge ab); empty if there is no such edge.
  std::vector<int> edge_shell(int a, int b) const;
  bool is_boundary_vertex(int v) const;

  // The boundary as a triangle mesh over the same vertex ids (unreferenced vertices stay unused).
  TriMesh boundary_surface() const;

  double signed_volume(int t) const;
  double total_volume() const;

  // Drops dead tets and vertices no tet uses; remaps attributes. Returns old->new vertex map.
  std::vector<int> compact();
  // How the last compact() renumbered (old id -> new id, -1 where dropped), and how many times it has
  // run: state kept by id across calls (ChangeSnapshot, the smoother's settled vertices) follows one
  // renumbering this way and starts over after more.
  struct Renumbering {
    std::uint64_t count = 0;
    std::vector<int> vertices, tets;
  };
  const Renumbering& last_renumbering() const { return renumbering_; }

  // Adjacency symmetry, exact positive orientation, vertex_tet, closed manifold boundary and the
  // Euler characteristics. expected_boundary_euler < -1000 skips that check.
  InvariantReport check_invariants(long expected_boundary_euler = 2) const;

 private:
  Renumbering renumbering_;
};

}  // namespace advol
