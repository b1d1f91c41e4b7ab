#pragma once
// The end of a run that left part of M's boundary short of T: vertices frozen away from T (T's
// creases or thin parts held their umbrella back) and faces whose corners are on T but whose middle
// is not (the mouth of a part thinner than l, capped by a face). Both set the run's Hausdorff
// distance and its "stalled" verdict (measured at l = 2%: bone, duck, foot stall on 1-3 vertices
// 0.3-0.5 l from T; hand_olivier, camile_hand on 2-5 such faces).
//
// Each round: every vertex farther than the pull's min_distance from T is pulled toward its closest
// point of T under the pull's quality floor (core/advance/boundary_projection.h); then, if asked,
// every boundary face whose centroid is farther than face_distance from T has its longest edge split
// at the point of T closest to its midpoint, where the new tets keep the floor; then a smoother pass
// that may not push a tet under the floor. Rounds stop when nothing moved. Then, if asked, second
// tries with the tets around relaxed (ReachTargetOptions::relax_stragglers). Runs after the last
// refinement: refining after a pull split the edges it stretched into flat tets that no later round
// removed (fandisk, l = 2%: min SJ 0.21 -> 0.12).
#include "core/advance/boundary_projection.h"
#include "core/advance/move_guard.h"
#include "core/interfaces/mesh_strategies.h"
#include "core/interfaces/target_queries.h"
#include "core/mesh/tet_mesh.h"

namespace advol {

struct ReachTargetOptions {
  BoundaryProjection pull;      // which vertices, and the quality floor
  double face_distance = 0;     // absolute; faces whose centroid is farther get split (0: never)
  // Absolute; with face_distance > 0, the rounds' splits (not the second tries below) also take faces
  // whose centroid is farther than this, where T curves too tightly for chords of length l (0: none
  // beyond face_distance). Cheap, and each split keeps the pull's floors.
  double chord_split_distance = 0;
  int rounds = 5;
  // After the rounds: each vertex still away from T is pulled onto it with the guard alone and the
  // tets around it relaxed toward pull's floors (core/advance/worst_tet_relaxation.h, with boundary
  // faces kept within relax_face_distance, absolute, of T); kept only where they all keep the floor
  // rule (see pull_with_relaxation in reach_target.cpp). Then, if face_distance > 0, each face still
  // away from T has its longest edge split at the midpoint and the new vertex pulled onto T the same
  // way (split_with_relaxation), for up to `rounds` rounds while splits are kept.
  bool relax_stragglers = false;
  double relax_face_distance = 0;
  // Before those splits, with relax_stragglers: the corners of faces away from T that are farther
  // than this (times the vertex's local length scale; 0: none) from T themselves, though nearer than
  // pull's min_distance, get the same second try (pull_corners_of_far_faces in reach_target.cpp).
  double corner_distance = 0;
};

struct ReachTargetStats {
  MoveStats pulls;
  long long face_splits = 0;
  long long relaxed_pulls = 0;
  long long relaxed_splits = 0;  // far faces' edges split onto T by the second try
};

// The boundary faces whose centroid is farther than `distance` from T, in index order (the far-face
// test of the splits below and of the loop's end, which reports such faces as a stall).
std::vector<int> faces_away(const TetMesh& mesh, const BoundaryIndex& boundary, const ClosestPointQuery& closest,
                            double distance);

ReachTargetStats reach_target(TetMesh& mesh, MoveGuard& guard, const ClosestPointQuery& closest, Smoother& smoother,
                              const ReachTargetOptions& options);

}  // namespace advol
