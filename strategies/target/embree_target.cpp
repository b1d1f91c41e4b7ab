#include "strategies/target/embree_target.h"

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <embree3/rtcore.h>

#include "core/geometry/predicates.h"
#include "core/geometry/triangle_distance.h"
#include "core/io/input_error.h"

namespace advol {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void check_surface(const TriMesh& t) {
  if (t.faces.empty()) throw InputError("ray caster: the target surface has no triangles");
  for (const Vec3& v : t.vertices)
    if (!v.allFinite()) throw InputError("ray caster: the target surface has a non-finite vertex");
  const int n = static_cast<int>(t.vertices.size());
  for (const Tri& f : t.faces)
    for (int i : f)
      if (i < 0 || i >= n) throw InputError("ray caster: a triangle refers to a missing vertex");
}

void record_embree_error(void* user, RTCError code, const char* message) {
  if (code == RTC_ERROR_NONE) return;
  auto* last = static_cast<std::string*>(user);
  *last = message ? message : "unknown Embree error";
}

// Smallest float radius that cannot prune a triangle at double distance r: Embree tests float boxes
// of float vertices against a float query point, each off by up to `slack` from the double geometry.
float search_radius(double r, double slack) {
  if (!std::isfinite(r)) return std::numeric_limits<float>::infinity();
  const double wanted = r * (1 + 1e-6) + slack;
  float f = static_cast<float>(wanted);
  if (static_cast<double>(f) < wanted) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

enum class Verdict { miss, hit, borderline };

struct RayTriangle {
  Verdict verdict = Verdict::miss;
  double t = 0;
};

// Möller-Trumbore in double for a unit direction d. Barycentrics within 1e-9 of an edge are
// "borderline": the caller settles those with the exact segment predicate, which is watertight
// across shared edges where two independent floating-point evaluations are not.
RayTriangle moller_trumbore(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 pv = d.cross(e2);
  const double det = e1.dot(pv);
  // A ray in the triangle's plane (or a degenerate triangle) has no single crossing: the faces
  // around it that the ray does cross give the hit.
  if (!(std::abs(det) > 1e-14 * e1.norm() * e2.norm())) return {};
  const double inv = 1.0 / det;
  const Vec3 s = o - a;
  const double u = s.dot(pv) * inv;
  const Vec3 q = s.cross(e1);
  const double v = d.dot(q) * inv;
  RayTriangle r;
  r.t = e2.dot(q) * inv;
  const double m = std::min({u, v, 1.0 - u - v});
  constexpr double kBorder = 1e-9;
  r.verdict = m > kBorder ? Verdict::hit : (m < -kBorder ? Verdict::miss : Verdict::borderline);
  return r;
}

}  // namespace

struct EmbreeTarget::Impl {
  TriMesh mesh;
  Vec3 centre = Vec3::Zero();  // float coordinates are taken relative to this, to keep precision
  double extent = 0;           // max |coordinate - centre| over the vertices
  double diagonal = 0;
  std::vector<int> vertex_face_offsets, vertex_faces;  // faces around each vertex (CSR)
  std::string last_error;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  double build_seconds = 0;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  double float_slack(const Vec3& p) const {
    return 4 * FLT_EPSILON * ((p - centre).lpNorm<Eigen::Infinity>() + extent) + 4 * FLT_MIN;
  }
  bool float_representable(const Vec3& p) const {
    return ((p - centre).array().abs() < 1e30).all();
  }

  void build_adjacency();
  void build_scene();
  ClosestPoint closest(const Vec3& p, double max_distance) const;
  ClosestPoint brute_force_closest(const Vec3& p, double max_distance) const;
  RayHit confirm(const Vec3& o, const Vec3& d, double max_distance, double segment_length, int face) const;
  RayHit first_hit(const Vec3& o, const Vec3& direction, double max_distance) const;
};

void EmbreeTarget::Impl::build_adjacency() {
  const size_t nv = mesh.vertices.size();
  vertex_face_offsets.assign(nv + 1, 0);
  for (const Tri& f : mesh.faces)
    for (int v : f) ++vertex_face_offsets[v + 1];
  for (size_t v = 0; v < nv; ++v) vertex_face_offsets[v + 1] += vertex_face_offsets[v];
  vertex_faces.resize(vertex_face_offsets[nv]);
  std::vector<int> fill(vertex_face_offsets.begin(), vertex_face_offsets.end() - 1);
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f)
    for (int v : mesh.faces[f]) vertex_faces[fill[v]++] = f;
}

void EmbreeTarget::Impl::build_scene() {
  device = rtcNewDevice(nullptr);
  if (!device) throw std::runtime_error("Embree: cannot create a device (error " +
                                        std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")");
  rtcSetDeviceErrorFunction(device, record_embree_error, &last_error);
  scene = rtcNewScene(device);
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                         3 * sizeof(float), mesh.vertices.size()));
  auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                            3 * sizeof(unsigned), mesh.faces.size()));
  if (!vb || !ib) {
    rtcReleaseGeometry(geom);
    throw std::runtime_error("Embree: cannot allocate the triangle buffers: " + last_error);
  }
  for (size_t i = 0; i < mesh.vertices.size(); ++i)
    for (int a = 0; a < 3; ++a) vb[3 * i + a] = static_cast<float>(mesh.vertices[i][a] - centre[a]);
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    for (int a = 0; a < 3; ++a) ib[3 * f + a] = static_cast<unsigned>(mesh.faces[f][a]);
  rtcCommitGeometry(geom);
  rtcAttachGeometry(scene, geom);  // geometry id 0
  rtcReleaseGeometry(geom);
  rtcCommitScene(scene);
  if (rtcGetDeviceError(device) != RTC_ERROR_NONE || !last_error.empty())
    throw std::runtime_error("Embree: building the scene failed: " + last_error);
}

namespace {

struct ClosestSearch {
  const TriMesh* mesh;
  Vec3 p;
  double slack;
  double best_d2 = kInf;
  int best_face = -1;
  Vec3 best_point = Vec3::Zero();

  // Returns true if the search radius should shrink to the new best distance.
  bool offer(int face) {
    const Tri& t = mesh->faces[face];
    const Vec3 q = closest_point_on_triangle(p, mesh->vertices[t[0]], mesh->vertices[t[1]], mesh->vertices[t[2]]);
    const double d2 = (q - p).squaredNorm();
    if (d2 < best_d2 || (d2 == best_d2 && face < best_face)) {
      const bool shrink = d2 < best_d2;
      best_d2 = d2;
      best_face = face;
      best_point = q;
      return shrink;
    }
    return false;
  }
};

bool closest_point_callback(RTCPointQueryFunctionArguments* args) {
  auto* search = static_cast<ClosestSearch*>(args->userPtr);
  if (!search->offer(static_cast<int>(args->primID))) return false;
  const float r = search_radius(std::sqrt(search->best_d2), search->slack);
  if (r >= args->query->radius) return false;
  args->query->radius = r;
  return true;
}

}  // namespace

ClosestPoint EmbreeTarget::Impl::brute_force_closest(const Vec3& p, double max_distance) const {
  ClosestSearch search{&mesh, p, 0};
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) search.offer(f);
  ClosestPoint out;
  out.distance = kInf;
  if (search.best_face >= 0 && std::sqrt(search.best_d2) <= max_distance)
    out = {search.best_point, std::sqrt(search.best_d2), search.best_face};
  return out;
}

ClosestPoint EmbreeTarget::Impl::closest(const Vec3& p, double max_distance) const {
  ClosestPoint out;
  out.distance = kInf;
  if (!p.allFinite() || !(max_distance >= 0)) return out;
  // Points beyond float range cannot be given to Embree; they are absurd but the answer is cheap.
  if (!float_representable(p)) return brute_force_closest(p, max_distance);
  // Embree visits BVH nodes in no nearest-first order, so a query from deep inside with a huge
  // radius evaluates many far triangles before the radius shrinks. Growing radii are cheaper: a
  // search that finds nothing within r costs little, and one that does is exact for that r.
  const double slack = float_slack(p);
  // Measured on buste from deep inside: 9.7 us with one unbounded search, 7.6 us growing from
  // diagonal/256 by 4x.
  const double first_radius = diagonal > 0 ? diagonal / 256 : max_distance;  // (a point-like T: one search)
  for (double r = std::min(max_distance, first_radius);; r = std::min(max_distance, 4 * r)) {
    ClosestSearch search{&mesh, p, slack};
    RTCPointQuery query;
    query.x = static_cast<float>(p.x() - centre.x());
    query.y = static_cast<float>(p.y() - centre.y());
    query.z = static_cast<float>(p.z() - centre.z());
    query.time = 0.f;
    query.radius = search_radius(r, slack);
    RTCPointQueryContext context;
    rtcInitPointQueryContext(&context);
    rtcPointQuery(scene, &query, &context, closest_point_callback, &search);
    const double d = std::sqrt(search.best_d2);
    if (search.best_face >= 0 && d <= r) return {search.best_point, d, search.best_face};
    if (r >= max_distance) return out;
  }
}

// Decides in double the faces around `face` (those sharing one of its vertices, itself included)
// and returns the nearest confirmed hit within max_distance (ties: smallest face id).
RayHit EmbreeTarget::Impl::confirm(const Vec3& o, const Vec3& d, double max_distance, double segment_length,
                                   int face) const {
  RayHit best;
  best.distance = kInf;
  const Tri& hit_tri = mesh.faces[face];
  for (int k = 0; k < 3; ++k) {
    const int v = hit_tri[k];
    for (int i = vertex_face_offsets[v]; i < vertex_face_offsets[v + 1]; ++i) {
      const int g = vertex_faces[i];
      const Tri& t = mesh.faces[g];
      // Visit each face once: skip it here if it also holds an earlier vertex of the hit face.
      bool seen = false;
      for (int j = 0; j < k; ++j) seen |= (t[0] == hit_tri[j] || t[1] == hit_tri[j] || t[2] == hit_tri[j]);
      if (seen) continue;
      const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
      const RayTriangle r = moller_trumbore(o, d, a, b, c);
      if (r.verdict == Verdict::miss || !(r.t >= 0 && r.t <= max_distance)) continue;
      if (r.verdict == Verdict::borderline && !segment_intersects_triangle(o, o + segment_length * d, a, b, c))
        continue;
      if (r.t < best.distance || (r.t == best.distance && g < best.face)) {
        best.hit = true;
        best.distance = r.t;
        best.face = g;
      }
    }
  }
  if (!best.hit) return RayHit{};
  best.point = o + best.distance * d;
  return best;
}

RayHit EmbreeTarget::Impl::first_hit(const Vec3& o, const Vec3& direction, double max_distance) const {
  const double length = direction.norm();
  if (!(length > 0) || !std::isfinite(length) || !o.allFinite() || !(max_distance >= 0)) return {};
  if (!float_representable(o)) return {};
  const Vec3 d = direction / length;
  // Long enough to cross all of T from o, so the exact predicate sees the whole ray's reach.
  const double segment_length = std::min(max_distance, (o - centre).norm() + diagonal);
  const float far = search_radius(max_distance, float_slack(o));
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  float tnear = 0.f;
  // A float hit that double precision rejects (a grazing ray at a silhouette) is stepped over.
  for (int round = 0; round < 8 && tnear <= far; ++round) {
    RTCRayHit rh;
    rh.ray.org_x = static_cast<float>(o.x() - centre.x());
    rh.ray.org_y = static_cast<float>(o.y() - centre.y());
    rh.ray.org_z = static_cast<float>(o.z() - centre.z());
    rh.ray.dir_x = static_cast<float>(d.x());
    rh.ray.dir_y = static_cast<float>(d.y());
    rh.ray.dir_z = static_cast<float>(d.z());
    rh.ray.tnear = tnear;
    rh.ray.tfar = far;
    rh.ray.time = 0.f;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return {};
    const RayHit hit = confirm(o, d, max_distance, segment_length, static_cast<int>(rh.hit.primID));
    if (hit.hit) return hit;
    tnear = std::nextafter(rh.ray.tfar, std::numeric_limits<float>::infinity());
  }
  return {};
}

EmbreeTarget::EmbreeTarget(const TriMesh& target) : impl_(std::make_unique<Impl>()) {
  check_surface(target);
  const auto start = std::chrono::steady_clock::now();
  impl_->mesh = target;
  const Box3 box = target.bounding_box();
  impl_->centre = box.centre();
  impl_->diagonal = box.diagonal();
  for (const Vec3& v : target.vertices)
    impl_->extent = std::max(impl_->extent, (v - impl_->centre).lpNorm<Eigen::Infinity>());
  impl_->build_adjacency();
  impl_->build_scene();
  impl_->build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

EmbreeTarget::~EmbreeTarget() = default;
EmbreeTarget::EmbreeTarget(EmbreeTarget&&) noexcept = default;
EmbreeTarget& EmbreeTarget::operator=(EmbreeTarget&&) noexcept = default;

ClosestPoint EmbreeTarget::closest(const Vec3& p) const { return impl_->closest(p, kInf); }
ClosestPoint EmbreeTarget::closest_within(const Vec3& p, double max_distance) const {
  return impl_->closest(p, max_distance);
}
RayHit EmbreeTarget::first_hit(const Vec3& origin, const Vec3& direction, double max_distance) const {
  return impl_->first_hit(origin, direction, max_distance);
}
const TriMesh& EmbreeTarget::mesh() const { return impl_->mesh; }
double EmbreeTarget::build_seconds() const { return impl_->build_seconds; }

}  // namespace advol
