#pragma once
// How much of T's volume a sizing field refines: the fraction of T's interior where the local length
// is below l. Coarse to fine (advance.coarse_factor) pays only where T is thick: where most of T is
// thinner than 2 l the coarse loop runs at the fine lengths anyway, and its coarser transitions into
// the thin parts stalled fronts that the single-scale loop fills (l = 2%: ant, blade, horse, memento,
// octa_flower, table4_2, table8, refined over 12-100% of their volume, against 0-8% where coarse to
// fine converged 1.2-2.5x faster).
#include "core/interfaces/mesh_strategies.h"
#include "core/interfaces/target_queries.h"
#include "core/mesh/tri_mesh.h"

namespace advol {

// Samples a regular grid of samples_per_axis^3 points over T's bounding box; a sample is inside T
// where the distance field is positive. 0 without a sizing field (l everywhere) or without samples
// inside.
double thin_volume_fraction(const TriMesh& target, const DistanceField& field, const SizingField* sizing,
                            int samples_per_axis = 40);

}  // namespace advol
