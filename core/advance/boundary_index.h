#pragma once
// The boundary of M as a face list with a uniform spatial hash grid over the faces' boxes. Built once
// per topology change (after refinement); a vertex move re-grids only that vertex's umbrella, so the
// move guard never tests the whole boundary.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/mesh/tet_mesh.h"

namespace advol {

class BoundaryIndex {
 public:
  // cell_size: about the boundary's edge length (the target edge length l).
  void build(const TetMesh& mesh, double cell_size);

  int num_faces() const { return static_cast<int>(faces_.size()); }
  const Tri& face(int f) const { return faces_[f]; }
  // The tet face it came from (valid until M's connectivity changes; then rebuild).
  const BoundaryFace& source(int f) const { return sources_[f]; }
  // Boundary faces incident to vertex v (its umbrella); empty for interior vertices.
  const int* umbrella_begin(int v) const { return umbrella_.data() + offsets_[v]; }
  const int* umbrella_end(int v) const { return umbrella_.data() + offsets_[v + 1]; }
  size_t umbrella_size(int v) const { return offsets_[v + 1] - offsets_[v]; }
  bool is_boundary_vertex(int v) const { return v < num_indexed_vertices() && umbrella_size(v) > 0; }
  int num_indexed_vertices() const { return static_cast<int>(offsets_.size()) - 1; }
  const std::vector<int>& boundary_vertices() const { return boundary_vertices_; }
  // Boundary neighbours of v (vertices sharing a boundary edge with v), sorted.
  std::vector<int> boundary_neighbours(int v) const;
  // The faces that replace the umbrella of `remove` when it collapses into its boundary neighbour
  // `keep`: its faces without `keep`, with `keep` in its place (the two on the edge vanish).
  std::vector<Tri> umbrella_after_collapse(int keep, int remove) const;

  // Re-grids the umbrella of v after its position changed in `mesh`.
  void update_vertex(const TetMesh& mesh, int v);

  // Calls visit(face) once for each face whose box overlaps `box`; visit returns false to stop early.
  // Returns false if stopped. Not thread-safe (uses a visit stamp).
  template <class Visit>
  bool for_each_face_near(const Box3& box, Visit visit) const;

  Box3 face_box(const TetMesh& mesh, int f) const;

 private:
  using CellKey = std::uint64_t;
  struct CellRange { int lo[3], hi[3]; };
  CellRange cells_of(const Box3& b) const;
  static CellKey key(int i, int j, int k) {
    return (CellKey(i + (1 << 20)) << 42) | (CellKey(j + (1 << 20)) << 21) | CellKey(k + (1 << 20));
  }
  void insert_face(int f, const Box3& b);
  void remove_face(int f);

  double cell_size_ = 1;
  std::vector<Tri> faces_;
  std::vector<BoundaryFace> sources_;
  std::vector<CellRange> face_cells_;
  std::vector<int> offsets_, umbrella_;  // CSR vertex -> incident faces
  std::vector<int> boundary_vertices_;
  std::unordered_map<CellKey, std::vector<int>> grid_;
  mutable std::vector<std::uint32_t> stamp_;
  mutable std::uint32_t current_stamp_ = 0;
};

template <class Visit>
bool BoundaryIndex::for_each_face_near(const Box3& box, Visit visit) const {
  const CellRange r = cells_of(box);
  if (++current_stamp_ == 0) { std::fill(stamp_.begin(), stamp_.end(), 0); current_stamp_ = 1; }
  for (int i = r.lo[0]; i <= r.hi[0]; ++i)
    for (int j = r.lo[1]; j <= r.hi[1]; ++j)
      for (int k = r.lo[2]; k <= r.hi[2]; ++k) {
        auto it = grid_.find(key(i, j, k));
        if (it == grid_.end()) continue;
        for (int f : it->second) {
          if (stamp_[f] == current_stamp_) continue;
          stamp_[f] = current_stamp_;
          if (!visit(f)) return false;
        }
      }
  return true;
}

}  // namespace advol
