#pragma once
// The last step of a run: tets with two or three faces on M's boundary that are still flat (scaled
// Jacobian below a bound) are peeled off (core/ops/boundary_peel.h), once, where the faces they
// expose stay near T. Why only here and only where the boundary stays near T: peeling during the
// final rounds (refinement.peel_below_sj = 0.2) raised bone's and chamfer's minimum scaled Jacobian
// but let the boundary drift off T elsewhere (buste, l = 2%: Hausdorff 1.6% -> 6.1% of the diagonal).
// Measured at l = 2% before this step: bone's only two tets under 0.2 were such wedges (min 0.141).
#include "core/interfaces/target_queries.h"
#include "core/mesh/tet_mesh.h"
#include "core/ops/boundary_peel.h"

namespace advol {

// Peels each tet with two or three boundary faces and scaled Jacobian below max_scaled_jacobian whose
// exposed faces all have their centroid within max_face_distance (absolute) of T. One pass.
BoundaryPeelStats peel_flat_tets_near_target(TetMesh& mesh, const ClosestPointQuery& closest,
                                             double max_scaled_jacobian, double max_face_distance);

}  // namespace advol
