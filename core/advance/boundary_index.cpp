#include "core/advance/boundary_index.h"

#include <algorithm>
#include <cmath>

namespace advol {

void BoundaryIndex::build(const TetMesh& mesh, double cell_size) {
  cell_size_ = cell_size > 0 ? cell_size : 1.0;
  sources_ = mesh.boundary_faces();
  faces_.clear();
  for (const auto& bf : sources_) faces_.push_back(mesh.face_vertices(bf.tet, bf.local));
  const int nv = mesh.num_vertices();
  offsets_.assign(nv + 1, 0);
  for (const auto& f : faces_) for (int v : f) ++offsets_[v + 1];
  for (int v = 0; v < nv; ++v) offsets_[v + 1] += offsets_[v];
  umbrella_.assign(offsets_[nv], 0);
  std::vector<int> fill(offsets_.begin(), offsets_.end() - 1);
  for (int f = 0; f < num_faces(); ++f) for (int v : faces_[f]) umbrella_[fill[v]++] = f;
  boundary_vertices_.clear();
  for (int v = 0; v < nv; ++v) if (umbrella_size(v) > 0) boundary_vertices_.push_back(v);

  // Between builds the boundary moves by a fraction of a cell, so most cells come back: their lists
  // are emptied, not freed, and refilled in face order (as a fresh grid would be); cells left empty
  // are dropped. Allocating every list anew was a third of a build.
  for (auto& cell : grid_) cell.second.clear();
  face_cells_.assign(faces_.size(), CellRange{});
  stamp_.assign(faces_.size(), 0);
  current_stamp_ = 0;
  for (int f = 0; f < num_faces(); ++f) insert_face(f, face_box(mesh, f));
  for (auto it = grid_.begin(); it != grid_.end();) it = it->second.empty() ? grid_.erase(it) : std::next(it);
}

std::vector<int> BoundaryIndex::boundary_neighbours(int v) const {
  std::vector<int> out;
  for (const int* f = umbrella_begin(v); f != umbrella_end(v); ++f)
    for (int u : faces_[*f]) if (u != v) out.push_back(u);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<Tri> BoundaryIndex::umbrella_after_collapse(int keep, int remove) const {
  std::vector<Tri> out;
  for (const int* f = umbrella_begin(remove); f != umbrella_end(remove); ++f) {
    Tri t = faces_[*f];
    if (std::find(t.begin(), t.end(), keep) != t.end()) continue;
    std::replace(t.begin(), t.end(), remove, keep);
    out.push_back(t);
  }
  return out;
}

Box3 BoundaryIndex::face_box(const TetMesh& mesh, int f) const {
  Box3 b;
  for (int v : faces_[f]) b.extend(mesh.positions[v]);
  return b;
}

BoundaryIndex::CellRange BoundaryIndex::cells_of(const Box3& b) const {
  CellRange r;
  for (int a = 0; a < 3; ++a) {
    // Clamp so that absurd coordinates cannot overflow the 21-bit key fields.
    r.lo[a] = static_cast<int>(std::clamp(std::floor(b.lo[a] / cell_size_), -1e6, 1e6));
    r.hi[a] = static_cast<int>(std::clamp(std::floor(b.hi[a] / cell_size_), -1e6, 1e6));
  }
  return r;
}

void BoundaryIndex::insert_face(int f, const Box3& b) {
  const CellRange r = cells_of(b);
  face_cells_[f] = r;
  for (int i = r.lo[0]; i <= r.hi[0]; ++i)
    for (int j = r.lo[1]; j <= r.hi[1]; ++j)
      for (int k = r.lo[2]; k <= r.hi[2]; ++k) grid_[key(i, j, k)].push_back(f);
}

void BoundaryIndex::remove_face(int f) {
  const CellRange& r = face_cells_[f];
  for (int i = r.lo[0]; i <= r.hi[0]; ++i)
    for (int j = r.lo[1]; j <= r.hi[1]; ++j)
      for (int k = r.lo[2]; k <= r.hi[2]; ++k) {
        auto it = grid_.find(key(i, j, k));
        if (it == grid_.end()) continue;
        auto& list = it->second;
        auto pos = std::find(list.begin(), list.end(), f);
        if (pos != list.end()) list.erase(pos);  // erase (not swap) keeps the order deterministic
        if (list.empty()) grid_.erase(it);
      }
}

void BoundaryIndex::update_vertex(const TetMesh& mesh, int v) {
  if (!is_boundary_vertex(v)) return;
  for (const int* f = umbrella_begin(v); f != umbrella_end(v); ++f) {
    const Box3 b = face_box(mesh, *f);
    const CellRange r = cells_of(b);
    const CellRange& old = face_cells_[*f];
    if (std::equal(r.lo, r.lo + 3, old.lo) && std::equal(r.hi, r.hi + 3, old.hi)) continue;
    remove_face(*f);
    insert_face(*f, b);
  }
}

}  // namespace advol
