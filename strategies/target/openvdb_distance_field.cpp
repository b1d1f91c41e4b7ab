#include "strategies/target/openvdb_distance_field.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>
#include <vector>

#include <openvdb/openvdb.h>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/MeshToVolume.h>

#include "core/io/input_error.h"

namespace advol {

namespace {

void initialize_openvdb_once() {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
}

// MeshDataAdapter for openvdb::tools::meshToVolume. Vertices are converted to index space in double
// here, instead of handing OpenVDB float world coordinates, so large coordinates lose nothing.
struct IndexSpaceTriangles {
  const std::vector<Tri>* faces;
  std::vector<openvdb::Vec3d> points;
  size_t polygonCount() const { return faces->size(); }
  size_t pointCount() const { return points.size(); }
  size_t vertexCount(size_t) const { return 3; }
  void getIndexSpacePoint(size_t n, size_t v, openvdb::Vec3d& pos) const { pos = points[(*faces)[n][v]]; }
};

void check_surface(const TriMesh& t) {
  if (t.faces.empty()) throw InputError("distance field: the target surface has no triangles");
  for (const Vec3& v : t.vertices)
    if (!v.allFinite()) throw InputError("distance field: the target surface has a non-finite vertex");
  const int n = static_cast<int>(t.vertices.size());
  for (const Tri& f : t.faces)
    for (int i : f)
      if (i < 0 || i >= n) throw InputError("distance field: a triangle refers to a missing vertex");
  if (!(t.bbox_diagonal() > 0)) throw InputError("distance field: the target surface has zero extent");
}

std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace

void OpenVdbFieldOptions::validate() const {
  // Below 1e-4 the grid would take minutes and gigabytes (0.1% already takes 27 s on buste).
  if (!(voxel_size_rel >= 1e-4 && voxel_size_rel <= 0.2))
    throw InputError("distance field: voxel_size_rel must be in [0.0001, 0.2], got " + number(voxel_size_rel));
  if (!(exterior_band_voxels >= 1 && exterior_band_voxels <= 100))
    throw InputError("distance field: exterior_band_voxels must be in [1, 100], got " +
                     number(exterior_band_voxels));
}

struct OpenVdbDistanceField::Impl {
  openvdb::FloatGrid::Ptr grid;
  openvdb::CoordBBox active_box;  // index-space box of the active voxels
  double voxel = 0;
  double background = 0;  // positive: OpenVDB's distances are negative inside
  Vec3 deepest = Vec3::Zero();
  double deepest_distance = 0;
  double build_seconds = 0;

  double sample(const Vec3& p) const {
    if (!p.allFinite()) return background;
    const openvdb::Vec3d ijk = grid->transform().worldToIndex(openvdb::Vec3d(p.x(), p.y(), p.z()));
    // Far points never reach the tree: cheaper, and keeps huge coordinates out of int Coords.
    for (int a = 0; a < 3; ++a)
      if (!(ijk[a] >= active_box.min()[a] - 1.0 && ijk[a] <= active_box.max()[a] + 1.0)) return background;
    // One unsafe (unregistered) accessor per call: the tree is never modified after construction,
    // so concurrent readers are fine and nothing is shared between threads.
    const openvdb::FloatGrid::ConstUnsafeAccessor acc = grid->getConstUnsafeAccessor();
    return openvdb::tools::BoxSampler::sample(acc, ijk);
  }

  void find_deepest(bool refine);
};

void OpenVdbDistanceField::Impl::find_deepest(bool refine) {
  float best = std::numeric_limits<float>::infinity();
  openvdb::Coord best_ijk;
  for (auto it = grid->cbeginValueOn(); it; ++it) {
    const float v = *it;
    // A tile (never expected inside a distance field, but legal) stands for its first voxel.
    const openvdb::Coord c = it.isVoxelValue() ? it.getCoord() : it.getBoundingBox().min();
    if (v < best || (v == best && c < best_ijk)) {
      best = v;
      best_ijk = c;
    }
  }
  if (!(best < 0))
    throw InputError("distance field: no voxel of size " + number(voxel) +
                     " lies inside the target surface (open surface, or thinner than a voxel); "
                     "try a smaller voxel_size_rel");

  openvdb::Vec3d ijk(best_ijk.x(), best_ijk.y(), best_ijk.z());
  const openvdb::Vec3d centre_ijk = ijk;
  if (refine) {
    // Gradient ascent cannot help here: a trilinear interpolant attains its maximum at a lattice
    // point, which is where we already are. A parabola through the voxel and its two neighbours on
    // each axis estimates where the true distance peaks between lattice points.
    const auto acc = grid->getConstUnsafeAccessor();
    for (int a = 0; a < 3; ++a) {
      openvdb::Coord lo = best_ijk, hi = best_ijk;
      lo[a] -= 1;
      hi[a] += 1;
      const double fm = acc.getValue(lo), f0 = best, fp = acc.getValue(hi);
      const double curvature = fm - 2 * f0 + fp;  // > 0 at a minimum of OpenVDB's (negated) distance
      if (curvature > 0) ijk[a] += std::clamp((fm - fp) / (2 * curvature), -0.5, 0.5);
    }
  }
  auto to_world = [&](const openvdb::Vec3d& i) {
    const openvdb::Vec3d w = grid->transform().indexToWorld(i);
    return Vec3(w.x(), w.y(), w.z());
  };
  deepest = to_world(ijk);
  deepest_distance = -sample(deepest);
  if (!(deepest_distance > 0)) {  // the fit left T: keep the voxel centre, which is inside
    deepest = to_world(centre_ijk);
    deepest_distance = -sample(deepest);
  }
}

OpenVdbDistanceField::OpenVdbDistanceField(const TriMesh& target, const OpenVdbFieldOptions& options)
    : impl_(std::make_unique<Impl>()) {
  options.validate();
  check_surface(target);
  initialize_openvdb_once();
  const auto start = std::chrono::steady_clock::now();

  impl_->voxel = options.voxel_size_rel * target.bbox_diagonal();
  const openvdb::math::Transform::Ptr xform = openvdb::math::Transform::createLinearTransform(impl_->voxel);
  IndexSpaceTriangles mesh{&target.faces, {}};
  mesh.points.reserve(target.vertices.size());
  for (const Vec3& v : target.vertices) mesh.points.push_back(xform->worldToIndex(openvdb::Vec3d(v.x(), v.y(), v.z())));
  // An interior band of float max fills the whole inside with distances (the seed needs the deepest).
  impl_->grid = openvdb::tools::meshToVolume<openvdb::FloatGrid>(
      mesh, *xform, static_cast<float>(options.exterior_band_voxels), std::numeric_limits<float>::max());
  impl_->background = impl_->grid->background();
  impl_->active_box = impl_->grid->evalActiveVoxelBoundingBox();
  if (impl_->grid->activeVoxelCount() == 0)
    throw InputError("distance field: the target surface produced an empty grid");
  impl_->find_deepest(options.refine_deepest);
  impl_->build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

OpenVdbDistanceField::~OpenVdbDistanceField() = default;
OpenVdbDistanceField::OpenVdbDistanceField(OpenVdbDistanceField&&) noexcept = default;
OpenVdbDistanceField& OpenVdbDistanceField::operator=(OpenVdbDistanceField&&) noexcept = default;

double OpenVdbDistanceField::signed_distance(const Vec3& p) const { return -impl_->sample(p); }
Vec3 OpenVdbDistanceField::deepest_point() const { return impl_->deepest; }
double OpenVdbDistanceField::deepest_distance() const { return impl_->deepest_distance; }
double OpenVdbDistanceField::voxel_size() const { return impl_->voxel; }
double OpenVdbDistanceField::outside_value() const { return -impl_->background; }
double OpenVdbDistanceField::build_seconds() const { return impl_->build_seconds; }
std::size_t OpenVdbDistanceField::memory_bytes() const { return static_cast<std::size_t>(impl_->grid->memUsage()); }
std::size_t OpenVdbDistanceField::active_voxels() const {
  return static_cast<std::size_t>(impl_->grid->activeVoxelCount());
}

}  // namespace advol
