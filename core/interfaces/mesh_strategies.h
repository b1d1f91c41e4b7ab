#pragma once
// The pluggable steps of the advancing-volumes loop that act on M itself. Implementations live in
// strategies/ and are made by name from JSON (strategies/registry.h).
#include <string>

#include "core/geometry/vec3.h"
#include "core/mesh/tet_mesh.h"

namespace advol {

class MoveGuard;

// Builds the start mesh M: a tet ball (or one tet) centred at `centre` whose bounding-box diagonal is
// `bbox_diagonal`, all tets positively oriented, adjacency built.
class StartShape {
 public:
  virtual ~StartShape() = default;
  virtual TetMesh build(const Vec3& centre, double bbox_diagonal) const = 0;
};

struct RefineStats {
  long long long_edges = 0, splits = 0, collapses = 0, peeled = 0, flips = 0, postponed = 0, unflippable = 0;
};

// Changes M's connectivity so that no edge is longer than the target edge length (and, for quality
// policies, removes edges that are too short and improves shapes). Must leave M valid: positive tets, same boundary shape.
class RefinementPolicy {
 public:
  virtual ~RefinementPolicy() = default;
  virtual RefineStats refine(TetMesh& mesh, double target_edge_length) = 0;
};

struct MoveStats {
  long long accepted = 0;  // moved the whole way
  long long bisected = 0;  // moved part of the way after halving
  long long undone = 0;    // every attempt refused; vertex left where it was
  MoveStats& operator+=(const MoveStats& o) {
    accepted += o.accepted; bisected += o.bisected; undone += o.undone;
    return *this;
  }
};

// The local target edge length inside T, as a fraction in (0, 1] of the global one: refinement keeps
// M's edges near scale_at(x) * l (vertex attribute "size_scale", core/ops/edge_sizing.h).
class SizingField {
 public:
  virtual ~SizingField() = default;
  virtual double scale_at(const Vec3& p) const = 0;
};

class ClosestPointQuery;

// Moves vertices of M to improve shapes; every move goes through the guard.
class Smoother {
 public:
  virtual ~Smoother() = default;
  virtual MoveStats smooth(TetMesh& mesh, MoveGuard& guard) = 0;
  // The loop hands over T's exact closest-point query before the first pass (it must outlive the
  // runs); smoothers that keep vertices near T use it, others ignore it.
  virtual void attach_target(const ClosestPointQuery* target) {}
};

}  // namespace advol
