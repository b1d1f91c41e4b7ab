// The advancing loop's parts: the move guard's refusals, activity and fronts, start shapes.
#include <catch2/catch.hpp>

#include <atomic>

#include "core/advance/advancing_volumes.h"
#include "core/advance/boundary_fit.h"
#include "core/advance/boundary_flips.h"
#include "core/advance/boundary_needles.h"
#include "core/advance/fronts.h"
#include "core/advance/boundary_projection.h"
#include "core/advance/final_peel.h"
#include "core/advance/move_guard.h"
#include "core/advance/reach_target.h"
#include "core/advance/straggler_collapse.h"
#include "core/advance/worst_tet_relaxation.h"
#include "core/ops/edge_sizing.h"
#include "core/ops/local_topology.h"
#include "core/quality/mesh_quality.h"
#include "core/quality/tet_quality.h"
#include "core/validate/self_intersections.h"
#include "mesh_builders.h"
#include "mesh_checks.h"
#include "strategies/start/icosphere_start.h"
#include "strategies/start/single_tet_start.h"

using namespace advol;

namespace {

// T for the guard tests: a sphere of the given radius around the origin.
TriMesh sphere_surface(double radius, int level = 3) {
  TriMesh s = unit_icosphere(level);
  for (auto& v : s.vertices) v *= radius;
  return s;
}

// A U of unit cubes (6 tets each) in one layer: cells (0,0) (1,0) (2,0) (2,1) (2,2) (1,2) (0,2).
TetMesh u_of_cubes() {
  TetMesh m;
  const int cells[7][2] = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}};
  auto vid = [&](int x, int y, int z) {
    const Vec3 p(x, y, z);
    for (int v = 0; v < m.num_vertices(); ++v) if (m.positions[v] == p) return v;
    return m.add_vertex(p);
  };
  for (const auto& c : cells) {
    const int corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    int ids[8];
    for (int k = 0; k < 8; ++k) ids[k] = vid(c[0] + corner[k][0], c[1] + corner[k][1], corner[k][2]);
    const int ring[6] = {1, 2, 3, 7, 4, 5};
    for (int k = 0; k < 6; ++k) test::add_positive_tet(m, {ids[0], ids[ring[k]], ids[ring[(k + 1) % 6]], ids[6]});
  }
  m.rebuild_adjacency();
  return m;
}

bool all_positive(const TetMesh& m) {
  for (int t = 0; t < m.tet_slots(); ++t)
    if (m.alive(t)) {
      const Tet& v = m.tets[t];
      if (orient3d(m.positions[v[0]], m.positions[v[1]], m.positions[v[2]], m.positions[v[3]]) <= 0) return false;
    }
  return true;
}

// Test doubles for the target queries: distance = a function of position; rays hit at that distance.
struct FakeTarget : DistanceField, ClosestPointQuery, RayCaster {
  std::function<double(const Vec3&)> distance;
  double signed_distance(const Vec3& p) const override { return distance(p); }
  Vec3 deepest_point() const override { return Vec3::Zero(); }
  ClosestPoint closest(const Vec3& p) const override { ClosestPoint c; c.point = p; c.distance = distance(p); c.face = 0; return c; }
  ClosestPoint closest_within(const Vec3& p, double) const override { return closest(p); }
  RayHit first_hit(const Vec3& o, const Vec3&, double) const override { RayHit h; h.hit = true; h.distance = distance(o); return h; }
};

}  // namespace

TEST_CASE("guard refuses a move that would invert a tet, bisecting to a valid position", "[advance]") {
  const TriMesh target = sphere_surface(10);
  const AabbTree tree(face_boxes(target));
  TetMesh m = test::single_tet();
  // Vertex 3 = (0,0,1) pushed to z = -1 flips the tet; halfway (z = 0) is flat; a quarter is valid.
  MoveGuard guard(m, target, tree, 0.5, GuardOptions{5});
  CHECK(guard.move(3, Vec3(0, 0, -1), TargetCheck::kNoCrossing) == MoveOutcome::kBisected);
  CHECK(m.positions[3].z() == Approx(0.5));
  CHECK(all_positive(m));
  CHECK(guard.refusals().inverted == 2);

  TetMesh n = test::single_tet();
  MoveGuard strict(n, target, tree, 0.5, GuardOptions{0});
  CHECK(strict.move(3, Vec3(0, 0, -1), TargetCheck::kNoCrossing) == MoveOutcome::kUndone);
  CHECK(n.positions[3] == Vec3(0, 0, 1));
}

TEST_CASE("guard refuses a move whose umbrella would cross the target surface", "[advance]") {
  const TriMesh target = sphere_surface(2.0);
  const AabbTree tree(face_boxes(target));
  TetMesh m = test::single_tet();
  MoveGuard guard(m, target, tree, 0.5, GuardOptions{6});
  // Out to x = 5 crosses T (radius 2); halving lands inside.
  const MoveOutcome o = guard.move(1, Vec3(5, 0, 0), TargetCheck::kNoCrossing);
  CHECK(o == MoveOutcome::kBisected);
  CHECK(m.positions[1].norm() < 2.0);
  CHECK(guard.refusals().target_crossing > 0);
  // Without the target check (final projection) the same move is accepted.
  TetMesh n = test::single_tet();
  MoveGuard free(n, target, tree, 0.5, GuardOptions{6});
  CHECK(free.move(1, Vec3(5, 0, 0), TargetCheck::kNone) == MoveOutcome::kAccepted);
}

TEST_CASE("guard refuses a move that makes M's boundary intersect itself", "[advance]") {
  const TriMesh target = sphere_surface(100);
  const AabbTree tree(face_boxes(target));
  TetMesh m = u_of_cubes();
  REQUIRE(m.check_invariants().ok);
  MoveGuard guard(m, target, tree, 0.5, GuardOptions{0});
  // The inner corner (0,1,1) of the first arm, pushed across the gap into the opposite arm.
  int v = -1;
  for (int i = 0; i < m.num_vertices(); ++i) if (m.positions[i] == Vec3(0, 1, 1)) v = i;
  REQUIRE(v >= 0);
  const Vec3 into_other_arm(0.5, 2.5, 1.0);
  CHECK_FALSE(guard.position_is_valid(v, into_other_arm, TargetCheck::kNoCrossing));
  CHECK(guard.move(v, into_other_arm, TargetCheck::kNoCrossing) == MoveOutcome::kUndone);
  CHECK(guard.refusals().self_intersection == 1);
  CHECK(guard.refusals().inverted == 0);
  // A small move into the gap is fine.
  CHECK(guard.move(v, Vec3(0, 1.3, 1.0), TargetCheck::kNoCrossing) == MoveOutcome::kAccepted);
  CHECK(m.check_invariants().ok);
}

TEST_CASE("a front splits in two when the vertices between its halves go inactive", "[advance]") {
  // Three unit cubes in a row along x: boundary vertices at x = 0, 1, 2, 3.
  TetMesh m;
  for (int x = 0; x <= 3; ++x)
    for (int y = 0; y <= 1; ++y)
      for (int z = 0; z <= 1; ++z) m.add_vertex(Vec3(x, y, z));
  auto id = [](int x, int y, int z) { return x * 4 + y * 2 + z; };
  for (int x = 0; x < 3; ++x) {
    const int c[8] = {id(x, 0, 0), id(x + 1, 0, 0), id(x + 1, 1, 0), id(x, 1, 0), id(x, 0, 1), id(x + 1, 0, 1), id(x + 1, 1, 1), id(x, 1, 1)};
    const int ring[6] = {1, 2, 3, 7, 4, 5};
    for (int k = 0; k < 6; ++k) test::add_positive_tet(m, {c[0], c[ring[k]], c[ring[(k + 1) % 6]], c[6]});
  }
  m.rebuild_adjacency();
  BoundaryIndex boundary;
  boundary.build(m, 1.0);
  FakeTarget target;
  const TargetQueries q{target, target, target};
  const ActivityOptions opt{0.1, 0.0};

  target.distance = [](const Vec3&) { return 1.0; };
  auto all = classify_activity(m, boundary, q, opt);
  CHECK(find_fronts(boundary, all).size() == 1);

  // The planes x = 1 and x = 2 reach T: the two ends become separate fronts.
  target.distance = [](const Vec3& p) { return (p.x() == 1 || p.x() == 2) ? 0.01 : 1.0; };
  auto split = classify_activity(m, boundary, q, opt);
  const auto fronts = find_fronts(boundary, split);
  REQUIRE(fronts.size() == 2);
  CHECK(fronts[0].size() == 4);
  CHECK(fronts[1].size() == 4);
  for (int v : fronts[0]) CHECK(m.positions[v].x() == 0);
  for (int v : fronts[1]) CHECK(m.positions[v].x() == 3);

  // A vertex that the field calls near but whose ray is still long keeps moving, at ray speed.
  struct LongRay : FakeTarget {
    RayHit first_hit(const Vec3&, const Vec3&, double) const override { RayHit h; h.hit = true; h.distance = 5; return h; }
  } ray_target;
  ray_target.distance = [](const Vec3&) { return 0.01; };
  const TargetQueries rq{ray_target, ray_target, ray_target};
  auto by_ray = classify_activity(m, boundary, rq, opt);
  CHECK(by_ray[0].active);
  CHECK(by_ray[0].by_ray);
  CHECK(by_ray[0].distance == 5);
}

TEST_CASE("with a memo, activity asks T again only at vertices that moved or whose normal turned", "[advance]") {
  // Every vertex of a single tet 0.05 from T (d = 0.1): each is a candidate, asked for its exact
  // distance and its ray. The counting target tells how many queries each call made.
  struct CountingTarget : FakeTarget {
    mutable std::atomic<int> closest_calls{0}, ray_calls{0};
    ClosestPoint closest(const Vec3& p) const override { ++closest_calls; return FakeTarget::closest(p); }
    RayHit first_hit(const Vec3& o, const Vec3& d, double m) const override { ++ray_calls; return FakeTarget::first_hit(o, d, m); }
  } target;
  target.distance = [](const Vec3& p) { return p.norm() > 1.05 ? 0.2 : 0.05; };
  TetMesh m = test::single_tet();
  BoundaryIndex boundary;
  boundary.build(m, 1.0);
  const TargetQueries q{target, target, target};
  const ActivityOptions opt{0.1, 0.0};
  ActivityMemo memo;
  auto same_as_without_memo = [&](const std::vector<VertexActivity>& with) {
    const std::vector<VertexActivity> without = classify_activity(m, boundary, q, opt);
    for (int v = 0; v < 4; ++v) {
      CHECK(with[v].active == without[v].active);
      CHECK(with[v].distance == without[v].distance);
    }
  };
  const auto first = classify_activity(m, boundary, q, opt, &memo);
  CHECK(target.closest_calls == 4);
  CHECK(target.ray_calls == 4);
  same_as_without_memo(first);
  target.closest_calls = target.ray_calls = 0;
  const auto again = classify_activity(m, boundary, q, opt, &memo);  // nothing moved: nothing asked
  CHECK(target.closest_calls == 0);
  CHECK(target.ray_calls == 0);
  same_as_without_memo(again);
  // Vertex 3 moves a little (still 0.05 from T): its distance and ray are asked anew; the others
  // keep their distances, and of their rays only vertex 0's is cast again, its normal turning with
  // vertex 3's faces (vertex 1's and 2's stay (1, 0, 0) and (0, 1, 0) wherever 3 is on the z axis).
  auto with_vertex_3_at = [&](const Vec3& p) {
    m.positions[3] = p;
    boundary.build(m, 1.0);
    target.closest_calls = target.ray_calls = 0;
    return classify_activity(m, boundary, q, opt, &memo);
  };
  const auto moved = with_vertex_3_at(Vec3(0, 0, 1.01));
  CHECK(target.closest_calls == 1);
  CHECK(target.ray_calls == 2);
  same_as_without_memo(moved);
  // Out to 0.2 from T, it is active by the field alone: nothing exact is asked of it.
  const auto out = with_vertex_3_at(Vec3(0, 0, 1.2));
  CHECK(target.closest_calls == 0);
  CHECK(out[3].active);
  same_as_without_memo(out);
}

TEST_CASE("where M's local length is shorter, a vertex must come nearer to T to count as there", "[advance][sizing]") {
  TetMesh m = test::single_tet();
  BoundaryIndex boundary;
  boundary.build(m, 1.0);
  FakeTarget target;
  target.distance = [](const Vec3&) { return 0.05; };  // every vertex 0.05 from T, d = 0.1
  const TargetQueries q{target, target, target};
  const ActivityOptions opt{0.1, 0.0};
  for (const auto& a : classify_activity(m, boundary, q, opt)) CHECK_FALSE(a.active);
  // Vertex 0's local length is a quarter of l: d there is 0.025, so it still has to move.
  m.vertex_attributes.get_or_add(kSizeScaleAttribute, 1.0)[0] = 0.25;
  const auto scaled = classify_activity(m, boundary, q, opt);
  CHECK(scaled[0].active);
  for (int v = 1; v < 4; ++v) CHECK_FALSE(scaled[v].active);
}

// A target that is one point: every closest-point query answers it.
struct PointTarget : ClosestPointQuery {
  Vec3 at;
  explicit PointTarget(const Vec3& p) : at(p) {}
  ClosestPoint closest(const Vec3& p) const override {
    ClosestPoint c;
    c.point = at;
    c.distance = (at - p).norm();
    c.face = 0;
    return c;
  }
  ClosestPoint closest_within(const Vec3& p, double) const override { return closest(p); }
};

TEST_CASE("a front vertex advances along its normal until it has stalled for the set number of iterations, then toward T", "[advance]") {
  TetMesh m = test::tet_ball(1);
  BoundaryIndex boundary;
  boundary.build(m, 1.0);
  const int v = boundary.boundary_vertices().front();
  const Vec3 normal = boundary_vertex_normal(m, boundary, v);
  // T's closest point off to the side of the normal, as for a vertex on a fold of M's front.
  Vec3 side = normal.cross(Vec3(1, 0, 0));
  if (side.norm() < 0.1) side = normal.cross(Vec3(0, 1, 0));
  const PointTarget target(m.positions[v] + 0.3 * side.normalized() + 0.1 * normal);
  const Vec3 to_target = (target.at - m.positions[v]).normalized();
  REQUIRE(normal.dot(to_target) < 0.5);

  CHECK((advance_direction(m, boundary, target, v, 1, 2) - normal).norm() < 1e-12);
  CHECK((advance_direction(m, boundary, target, v, 2, 2) - to_target).norm() < 1e-12);
  CHECK((advance_direction(m, boundary, target, v, 7, 2) - to_target).norm() < 1e-12);
  CHECK((advance_direction(m, boundary, target, v, 7, 0) - normal).norm() < 1e-12);  // 0: the thesis's rule
}

TEST_CASE("a final round is settled when it moves the mean quality less than the gain and the worst tet hardly at all", "[advance]") {
  const RoundQuality before{0.700, 0.300, 20.0};
  CHECK_FALSE(final_round_settled({before}, 0.0005));  // no round yet
  CHECK(final_round_settled({before, {0.7004, 0.3005, 20.05}}, 0.0005));
  CHECK(final_round_settled({before, {0.6996, 0.2995, 19.95}}, 0.0005));  // either way
  CHECK_FALSE(final_round_settled({before, {0.7006, 0.300, 20.0}}, 0.0005));  // mean still moving
  CHECK_FALSE(final_round_settled({before, {0.700, 0.302, 20.0}}, 0.0005));   // worst SJ moved
  CHECK_FALSE(final_round_settled({before, {0.700, 0.300, 20.2}}, 0.0005));   // worst dihedral moved
  // Only the last two entries count.
  CHECK(final_round_settled({{0.5, 0.1, 5.0}, before, {0.7001, 0.300, 20.0}}, 0.0005));
}

TEST_CASE("start shapes are valid balls with the requested bounding-box diagonal", "[advance]") {
  const Vec3 centre(1, 2, 3);
  for (int level = 0; level <= 2; ++level) {
    IcosphereOptions o;
    o.level = level;
    TetMesh m = IcosphereStart(o).build(centre, 0.5);
    INFO("level " << level);
    CHECK(m.check_invariants().ok);
    CHECK(m.num_live_tets() == 20 * (1 << (2 * level)));
    CHECK(m.boundary_surface().bounding_box().diagonal() == Approx(0.5));
    CHECK((m.boundary_surface().bounding_box().centre() - centre).norm() < 0.05);
  }
  TetMesh t = SingleTetStart(SingleTetOptions{}).build(centre, 0.5);
  CHECK(t.check_invariants().ok);
  CHECK(t.boundary_surface().bounding_box().diagonal() == Approx(0.5));
}

namespace {

// A tet ball (level 2) under a guard whose T is far out of the way, and the ball's own sphere as the
// T that the distance checks of the boundary edits read.
struct BallOnItsSphere {
  TriMesh far_target = sphere_surface(100);
  AabbTree tree{face_boxes(far_target)};
  FakeTarget unit_sphere;
  TetMesh m = test::tet_ball(2);
  MoveGuard guard{m, far_target, tree, 0.5, GuardOptions{8}};
  BallOnItsSphere() { unit_sphere.distance = [](const Vec3& p) { return std::abs(p.norm() - 1.0); }; }
};

}  // namespace

TEST_CASE("needle collapse removes a thin boundary triangle and keeps M valid", "[advance]") {
  BallOnItsSphere ball;
  TetMesh& m = ball.m;
  MoveGuard& guard = ball.guard;
  const FakeTarget& unit_sphere = ball.unit_sphere;
  // A boundary vertex slid 90% of the way to a boundary neighbour: its faces on that edge turn into needles.
  const int v = guard.boundary().boundary_vertices().front();
  const int u = guard.boundary().boundary_neighbours(v).front();
  const Vec3 towards = m.positions[v] + 0.9 * (m.positions[u] - m.positions[v]);
  REQUIRE(guard.move(v, towards, TargetCheck::kNone) != MoveOutcome::kUndone);
  const double volume = m.total_volume();
  const double worst_before = mesh_quality(m).scaled_jacobian.min;
  const int tets_before = m.num_live_tets();

  SECTION("collapsed when the new faces stay near T") {
    const NeedleCollapseStats s = collapse_boundary_needles(m, guard, unit_sphere, {20.0, 0.2});
    CHECK(s.candidates > 0);
    CHECK(s.applied >= 1);
    BoundaryIndex fresh;  // the index is rebuilt lazily inside; on return it is M's boundary
    fresh.build(m, 0.5);
    REQUIRE(guard.boundary().num_faces() == fresh.num_faces());
    for (int f = 0; f < fresh.num_faces(); ++f) CHECK(guard.boundary().face(f) == fresh.face(f));
    m.compact();
    REQUIRE(m.check_invariants().ok);
    CHECK(m.total_volume() == Approx(volume).epsilon(0.05));  // one boundary vertex fewer, nearly the same ball
    CHECK(mesh_quality(m).inverted == 0);
    CHECK(mesh_quality(m).scaled_jacobian.min > worst_before);
    const TriMesh b = m.boundary_surface();
    CHECK(find_self_intersections(b.vertices, b.faces, std::vector<char>(b.faces.size(), 1), 1).pairs == 0);
  }
  SECTION("needles near each other and far apart in one call: each judged on the boundary as it is") {
    // Three more vertices slid towards a neighbour: one beside v (its collapse meets v's), two elsewhere.
    std::vector<int> slid = {v};
    for (int w : guard.boundary().boundary_vertices()) {
      if (slid.size() == 4) break;
      const bool beside = std::find(slid.begin(), slid.end(), w) == slid.end() &&
                          (slid.size() == 1 ? (m.positions[w] - m.positions[v]).norm() < 0.9
                                            : (m.positions[w] - m.positions[v]).norm() > 1.2);
      if (!beside) continue;
      const int n = guard.boundary().boundary_neighbours(w).back();
      if (guard.move(w, m.positions[w] + 0.85 * (m.positions[n] - m.positions[w]), TargetCheck::kNone) != MoveOutcome::kUndone)
        slid.push_back(w);
    }
    REQUIRE(slid.size() == 4);
    const NeedleCollapseStats s = collapse_boundary_needles(m, guard, unit_sphere, {20.0, 0.2});
    CHECK(s.applied >= 3);
    m.compact();
    REQUIRE(m.check_invariants().ok);
    CHECK(mesh_quality(m).inverted == 0);
    const TriMesh b = m.boundary_surface();
    CHECK(find_self_intersections(b.vertices, b.faces, std::vector<char>(b.faces.size(), 1), 1).pairs == 0);
  }
  SECTION("refused when the new faces would stray from T farther than the faces they replace") {
    // A T that passes exactly through the centroids of M's current boundary faces and nowhere else.
    std::vector<Vec3> centroids;
    for (int f = 0; f < guard.boundary().num_faces(); ++f) {
      const Tri& t = guard.boundary().face(f);
      centroids.push_back((m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]) / 3.0);
    }
    FakeTarget through_centroids;
    through_centroids.distance = [&](const Vec3& p) {
      for (const Vec3& c : centroids) if ((p - c).norm() < 1e-12) return 0.0;
      return 1.0;
    };
    const NeedleCollapseStats s = collapse_boundary_needles(m, guard, through_centroids, {20.0, 1e-9});
    CHECK(s.candidates > 0);
    CHECK(s.applied == 0);
    CHECK(s.refused_distance > 0);
    CHECK(m.num_live_tets() == tets_before);
  }
}

TEST_CASE("boundary flips turn an edge that is not Delaunay on M's boundary and keep M valid", "[advance]") {
  BallOnItsSphere ball;
  TetMesh& m = ball.m;
  MoveGuard& guard = ball.guard;
  const FakeTarget& unit_sphere = ball.unit_sphere;
  // A boundary vertex c slid along the sphere most of the way to the middle of its face's opposite
  // edge ab: the angle at c opens up, and ab stops being Delaunay.
  const Tri face = guard.boundary().face(0);
  const int c = face[0], a = face[1], b = face[2];
  const double radius = m.positions[c].norm();
  const Vec3 middle = 0.5 * (m.positions[a] + m.positions[b]);
  const Vec3 towards = (m.positions[c] + 0.9 * (middle - m.positions[c])).normalized() * radius;
  REQUIRE(guard.move(c, towards, TargetCheck::kNone) == MoveOutcome::kAccepted);
  REQUIRE(angle_at_deg(m.positions[c], m.positions[a], m.positions[b]) > 140);
  const EdgeRing ring = edge_ring(m, a, b);
  REQUIRE(ring.ok);
  // The tets made of a or b and the ring's vertices: the ring's tets now, the flip's new tets after.
  auto worst_on_ring = [&] {
    double worst = 1;
    for (int t = 0; t < m.tet_slots(); ++t) {
      if (!m.alive(t)) continue;
      int on_ring = 0, ends = 0;
      for (int v : m.tets[t]) {
        ends += v == a || v == b;
        on_ring += std::find(ring.ring.begin(), ring.ring.end(), v) != ring.ring.end();
      }
      if (ends == 0 || ends + on_ring < 4) continue;
      const Tet& x = m.tets[t];
      worst = std::min(worst, tet_mean_ratio(m.positions[x[0]], m.positions[x[1]], m.positions[x[2]], m.positions[x[3]]));
    }
    return worst;
  };
  const double worst_before = worst_on_ring();
  const std::vector<Tet> tets_before = m.tets;
  BoundaryFlipOptions o;
  o.max_normal_angle_deg = 30;
  o.max_face_distance = 0.2;

  SECTION("flipped, with better tets, a manifold embedded boundary and an index equal to a fresh one") {
    const BoundaryFlipStats s = flip_boundary_edges(m, guard, unit_sphere, o);
    CHECK(s.candidates >= 1);
    CHECK(s.applied >= 1);
    CHECK_FALSE(edge_exists(m, a, b));
    BoundaryIndex fresh;
    fresh.build(m, 0.5);
    REQUIRE(guard.boundary().num_faces() == fresh.num_faces());
    for (int f = 0; f < fresh.num_faces(); ++f) CHECK(guard.boundary().face(f) == fresh.face(f));
    REQUIRE(m.check_invariants().ok);
    CHECK(mesh_quality(m).inverted == 0);
    CHECK(worst_on_ring() > worst_before + o.min_gain);
    CHECK(edge_exists(m, ring.ring.front(), ring.ring.back()));
    const TriMesh boundary = m.boundary_surface();
    CHECK(find_self_intersections(boundary.vertices, boundary.faces, std::vector<char>(boundary.faces.size(), 1), 1).pairs == 0);
  }
  SECTION("refused where the faces meet at a crease sharper than the angle allowed") {
    o.max_normal_angle_deg = 0.01;  // the ball's neighbouring faces differ by more
    const BoundaryFlipStats s = flip_boundary_edges(m, guard, unit_sphere, o);
    CHECK(s.candidates == 0);
    CHECK(m.tets == tets_before);
  }
  SECTION("without a gain refused, unless the new tets reach accept_mean_ratio") {
    o.min_gain = 1;  // no flip can gain a whole unit of mean ratio
    const BoundaryFlipStats refused = flip_boundary_edges(m, guard, unit_sphere, o);
    CHECK(refused.applied == 0);
    CHECK(refused.refused_quality >= 1);
    CHECK(m.tets == tets_before);
    o.accept_mean_ratio = 0.05;
    const BoundaryFlipStats accepted = flip_boundary_edges(m, guard, unit_sphere, o);
    CHECK(accepted.applied >= 1);
    CHECK_FALSE(edge_exists(m, a, b));
    REQUIRE(m.check_invariants().ok);
    CHECK(worst_on_ring() >= o.accept_mean_ratio);
  }
  SECTION("with avoid_target, refused where a new face would cross T, and flipped without it") {
    // T: a tiny triangle across the middle of the new edge cd, square to it. It meets both new faces
    // (they hold cd) and neither old one.
    const Vec3 pc = m.positions[ring.ring.front()], pd = m.positions[ring.ring.back()];
    const Vec3 mid = 0.5 * (pc + pd), axis = (pd - pc).normalized();
    Vec3 u = axis.cross(Vec3(0, 0, 1));
    if (u.norm() < 0.1) u = axis.cross(Vec3(1, 0, 0));
    u.normalize();
    const Vec3 w = axis.cross(u);
    const double r = 1e-3 * (pd - pc).norm();
    TriMesh wall;
    wall.vertices = {mid + r * u, mid - 0.5 * r * u + 0.866 * r * w, mid - 0.5 * r * u - 0.866 * r * w};
    wall.faces = {Tri{0, 1, 2}};
    const AabbTree wall_tree(face_boxes(wall));
    MoveGuard walled(m, wall, wall_tree, 0.5, GuardOptions{8});
    o.avoid_target = true;
    const BoundaryFlipStats refused = flip_boundary_edges(m, walled, unit_sphere, o);
    CHECK(edge_exists(m, a, b));
    CHECK(refused.refused_intersection >= 1);
    o.avoid_target = false;
    flip_boundary_edges(m, walled, unit_sphere, o);
    CHECK_FALSE(edge_exists(m, a, b));
    REQUIRE(m.check_invariants().ok);
  }
  SECTION("refused where the new faces would stray from T farther than the faces they replace") {
    std::vector<Vec3> centroids;  // a T through the centroids of M's current boundary faces only
    for (int f = 0; f < guard.boundary().num_faces(); ++f) centroids.push_back(centroid(m.positions, guard.boundary().face(f)));
    FakeTarget through_centroids;
    through_centroids.distance = [&](const Vec3& p) {
      for (const Vec3& x : centroids) if ((p - x).norm() < 1e-12) return 0.0;
      return 1.0;
    };
    o.max_face_distance = 1e-9;
    const BoundaryFlipStats s = flip_boundary_edges(m, guard, through_centroids, o);
    CHECK(s.candidates >= 1);
    CHECK(s.applied == 0);
    CHECK(s.refused_distance >= 1);
    CHECK(m.tets == tets_before);
  }
}

// T = the unit sphere, with exact radial closest points (the ball's boundary vertices lie on it).
struct UnitSphereTarget : ClosestPointQuery {
  ClosestPoint closest(const Vec3& p) const override {
    ClosestPoint c;
    c.point = p / p.norm();
    c.distance = std::abs(p.norm() - 1.0);
    c.face = 0;
    return c;
  }
  ClosestPoint closest_within(const Vec3& p, double) const override { return closest(p); }
};

constexpr double kInf = std::numeric_limits<double>::infinity();

double star_worst(const TetMesh& m, int v) {
  double worst = 1;
  for (int t : m.vertex_star(v)) {
    const Tet& x = m.tets[t];
    worst = std::min(worst, tet_scaled_jacobian(m.positions[x[0]], m.positions[x[1]], m.positions[x[2]], m.positions[x[3]]));
  }
  return worst;
}

// A tet ball whose boundary vertices lie on the unit sphere T, with a guard whose own T is out of the way.
struct BallInUnitSphere {
  const TriMesh far_target = sphere_surface(100);
  const AabbTree tree{face_boxes(far_target)};
  UnitSphereTarget unit_sphere;  // not const: clang rejects a const member whose class has no user-provided constructor
  TetMesh mesh = test::tet_ball(2);
  MoveGuard guard{mesh, far_target, tree, 0.5, GuardOptions{8}};
};

TEST_CASE("the quality-floored projection brings a boundary vertex left short of T back onto T and keeps its star valid", "[advance]") {
  BallInUnitSphere ball;
  TetMesh& m = ball.mesh;
  MoveGuard& guard = ball.guard;
  const UnitSphereTarget& unit_sphere = ball.unit_sphere;
  const int v = guard.boundary().boundary_vertices().front();
  const Vec3 on_sphere = m.positions[v];
  REQUIRE(unit_sphere.closest(on_sphere).distance < 1e-12);
  // Dented inwards by a fifth of the radius: a vertex the advance left short of T.
  REQUIRE(guard.move(v, 0.8 * on_sphere, TargetCheck::kNone) == MoveOutcome::kAccepted);
  const double dented_worst = star_worst(m, v);
  const std::vector<Vec3> before = m.positions;

  SECTION("pulled onto T when its star keeps the quality floor") {
    const MoveStats s = project_boundary_onto_target(m, guard, unit_sphere, {0.05, kInf, 0.2, 0, 4});
    CHECK(s.accepted == 1);
    CHECK(s.undone == 0);
    CHECK(unit_sphere.closest(m.positions[v]).distance < 1e-9);
    CHECK(star_worst(m, v) >= std::min(0.2, dented_worst));
    CHECK(all_positive(m));
    for (int u = 0; u < m.num_vertices(); ++u)
      if (u != v) CHECK(m.positions[u] == before[u]);  // every other vertex is within reach: left alone
  }
  SECTION("left where it is when it is within reach") {
    const MoveStats s = project_boundary_onto_target(m, guard, unit_sphere, {0.25, kInf, 0.2, 0, 4});
    CHECK(s.accepted + s.bisected + s.undone == 0);
    CHECK(m.positions == before);
  }
  SECTION("never leaves the star worse than it was when the floor is out of reach") {
    // No tet reaches a scaled Jacobian of 1, so the floor is the dented star's own worst.
    const MoveStats s = project_boundary_onto_target(m, guard, unit_sphere, {0.05, kInf, 1.0, 0, 4});
    CHECK(s.accepted + s.bisected + s.undone == 1);
    CHECK(star_worst(m, v) >= dented_worst);
    CHECK(all_positive(m));
  }
}

// The ball's faces are chords of the unit sphere: every middle lies inside it. Fitted, the vertices
// move out and the faces cross the sphere, so their middles come nearer to it.
TEST_CASE("the boundary fit moves the vertices of a chorded ball out so that its faces straddle the sphere", "[advance]") {
  BallInUnitSphere ball;
  TetMesh& m = ball.mesh;
  MoveGuard& guard = ball.guard;
  const UnitSphereTarget& unit_sphere = ball.unit_sphere;
  const BoundaryIndex& boundary = guard.boundary();
  auto middle_distances = [&] {
    double sum = 0, worst = 0;
    for (int f = 0; f < boundary.num_faces(); ++f) {
      const Tri& t = boundary.face(f);
      const double d = unit_sphere.closest((m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]) / 3.0).distance;
      sum += d;
      worst = std::max(worst, d);
    }
    return std::make_pair(sum / boundary.num_faces(), worst);
  };
  const auto [mean_before, worst_before] = middle_distances();
  REQUIRE(mean_before > 1e-3);
  const MeshQualityBrief quality_before = mesh_quality_brief(m);
  const std::vector<Vec3> before = m.positions;
  BoundaryFitOptions fit;
  fit.share = 0.75;
  fit.floors = {0, kInf, 0.2, 15, 4};

  SECTION("the middles come nearer to T and every vertex stays within the cap, outside T") {
    fit.max_offset = 0.5;  // out of the way
    const MoveStats s = fit_boundary_to_target(m, guard, unit_sphere, fit);
    CHECK(s.accepted == static_cast<long long>(boundary.boundary_vertices().size()));
    const auto [mean_after, worst_after] = middle_distances();
    CHECK(mean_after < 0.5 * mean_before);
    CHECK(worst_after < worst_before);
    double farthest_vertex = 0;
    for (int v : boundary.boundary_vertices()) {
      CHECK(m.positions[v].norm() > 1.0);  // out, not in: the chords lie inside
      farthest_vertex = std::max(farthest_vertex, unit_sphere.closest(m.positions[v]).distance);
    }
    CHECK(farthest_vertex < worst_before);  // a vertex is never put farther out than the worst chord was in
    for (int v = 0; v < m.num_vertices(); ++v)
      if (!boundary.is_boundary_vertex(v)) CHECK(m.positions[v] == before[v]);
    CHECK(all_positive(m));
    CHECK(mesh_quality_brief(m).min_sj >= std::min(0.2, quality_before.min_sj));
  }
  SECTION("no vertex moves farther than the cap") {
    fit.max_offset = 1e-4;
    fit_boundary_to_target(m, guard, unit_sphere, fit);
    for (int v = 0; v < m.num_vertices(); ++v) CHECK((m.positions[v] - before[v]).norm() <= 1e-4 * (1 + 1e-12));
  }
}

TEST_CASE("a floored move stops where the vertex's star would fall under the floor, where the guard alone goes on flattening it", "[advance]") {
  const TriMesh far_target = sphere_surface(100);
  const AabbTree tree(face_boxes(far_target));
  TetMesh m = test::tet_ball(2);
  MoveGuard guard(m, far_target, tree, 0.5, GuardOptions{8});
  const int v = guard.boundary().boundary_vertices().front();
  const double worst_before = star_worst(m, v);
  // Deep inwards: the guard's bisection stops only at a non-positive tet.
  const Vec3 destination = 0.1 * m.positions[v];
  const double floor = std::min(0.2, worst_before);

  TetMesh unfloored = m;
  MoveGuard plain(unfloored, far_target, tree, 0.5, GuardOptions{8});
  REQUIRE(plain.move(v, destination, TargetCheck::kNone) != MoveOutcome::kUndone);
  REQUIRE(star_worst(unfloored, v) < floor);  // else the floor below would have nothing to stop

  BoundaryProjection floors;
  floors.min_scaled_jacobian = 0.2;
  floors.max_halvings = 8;
  MoveStats stats;
  const Vec3 from = m.positions[v];
  const MoveOutcome o = move_keeping_floor(m, guard, v, destination, floors, TargetCheck::kNoCrossing, stats);
  CHECK(stats.accepted + stats.bisected + stats.undone == 1);
  CHECK(star_worst(m, v) >= floor);
  CHECK(all_positive(m));
  CHECK(o == MoveOutcome::kBisected);  // part of the way: the floor binds, but not at the start
  CHECK(m.positions[v] != from);
}

struct NoSmoothing : Smoother {
  MoveStats smooth(TetMesh&, MoveGuard&) override { return {}; }
};

// Distances from T of M's boundary face centroids.
std::vector<double> face_centroid_distances(const TetMesh& m, const ClosestPointQuery& target) {
  std::vector<double> d;
  const TriMesh b = m.boundary_surface();
  for (const auto& t : b.faces) d.push_back(target.closest((b.vertices[t[0]] + b.vertices[t[1]] + b.vertices[t[2]]) / 3.0).distance);
  return d;
}

long long count_over(const std::vector<double>& values, double limit) {
  return std::count_if(values.begin(), values.end(), [&](double x) { return x > limit; });
}

TEST_CASE("reaching T at the end splits faces whose middle is away from T, with the new vertices on T", "[advance]") {
  const TriMesh far_target = sphere_surface(100);
  const AabbTree tree(face_boxes(far_target));
  const UnitSphereTarget unit_sphere;
  TetMesh m = test::tet_ball(1);  // every boundary vertex on the unit sphere, the faces chords inside it
  MoveGuard guard(m, far_target, tree, 0.5, GuardOptions{8});
  NoSmoothing no_smoothing;
  const std::vector<double> before = face_centroid_distances(m, unit_sphere);
  const double far = 0.9 * *std::max_element(before.begin(), before.end());
  const long long far_before = count_over(before, far);
  REQUIRE(far_before > 0);
  const double worst_before = mesh_quality(m).scaled_jacobian.min;
  ReachTargetOptions o;
  o.pull.min_distance = 0.05;
  o.pull.min_scaled_jacobian = 0.1;
  o.face_distance = far;
  o.rounds = 3;
  const ReachTargetStats s = reach_target(m, guard, unit_sphere, no_smoothing, o);
  CHECK(s.face_splits > 0);
  REQUIRE(m.check_invariants().ok);
  CHECK(all_positive(m));
  CHECK(count_over(face_centroid_distances(m, unit_sphere), far) < far_before);
  CHECK(mesh_quality(m).scaled_jacobian.min >= std::min(worst_before, 0.1));
  for (int v : guard.boundary().boundary_vertices()) CHECK(unit_sphere.closest(m.positions[v]).distance < 1e-9);

  SECTION("and leaves M alone when no face is away from T and no vertex is") {
    TetMesh fresh = test::tet_ball(1);
    MoveGuard fresh_guard(fresh, far_target, tree, 0.5, GuardOptions{8});
    const int tets = fresh.num_live_tets();
    const std::vector<Vec3> positions = fresh.positions;
    o.face_distance = 1.0;  // no centroid is that far
    const ReachTargetStats none = reach_target(fresh, fresh_guard, unit_sphere, no_smoothing, o);
    CHECK(none.face_splits == 0);
    CHECK(none.pulls.accepted + none.pulls.bisected == 0);
    CHECK(fresh.num_live_tets() == tets);
    CHECK(fresh.positions == positions);

    // With no face that far, a chord split distance under the faces' stray splits them all the same.
    o.chord_split_distance = far;
    const ReachTargetStats chords = reach_target(fresh, fresh_guard, unit_sphere, no_smoothing, o);
    CHECK(chords.face_splits > 0);
    REQUIRE(fresh.check_invariants().ok);
    CHECK(all_positive(fresh));
    CHECK(count_over(face_centroid_distances(fresh, unit_sphere), far) < far_before);
    for (int v : fresh_guard.boundary().boundary_vertices()) CHECK(unit_sphere.closest(fresh.positions[v]).distance < 1e-9);
  }
}

TEST_CASE("the final peel removes a flat boundary tet only where the faces it exposes stay near T", "[advance]") {
  FakeTarget target;
  // The upper tet is flat (its apex 1e-4 above the shared face) and has three boundary faces.
  TetMesh m = test::two_tets_sharing_face(Vec3(0.3, 0.3, -1), Vec3(0.3, 0.3, 1e-4));
  const double lower_volume = std::max(m.signed_volume(0), m.signed_volume(1));  // the tet that stays
  SECTION("peeled when T runs through the exposed face") {
    target.distance = [](const Vec3& p) { return std::abs(p.z()); };
    const BoundaryPeelStats s = peel_flat_tets_near_target(m, target, 0.2, 0.01);
    CHECK(s.candidates == 1);
    CHECK(s.peeled == 1);
    m.compact();
    test::require_valid(m, lower_volume);
    CHECK(m.num_live_tets() == 1);
  }
  SECTION("kept when the exposed face is away from T") {
    target.distance = [](const Vec3& p) { return std::abs(p.z() - 0.5); };
    const BoundaryPeelStats s = peel_flat_tets_near_target(m, target, 0.2, 0.01);
    CHECK(s.candidates == 1);
    CHECK(s.peeled == 0);
    CHECK(m.num_live_tets() == 2);
  }
  SECTION("kept when it is not flat") {
    target.distance = [](const Vec3& p) { return std::abs(p.z()); };
    const BoundaryPeelStats s = peel_flat_tets_near_target(m, target, 1e-6, 0.01);
    CHECK(s.candidates == 0);
    CHECK(m.num_live_tets() == 2);
  }
}

TEST_CASE("the worst-tet relaxation raises the worst tet of a dented star and keeps boundary vertices on T", "[advance]") {
  const TriMesh far_target = sphere_surface(100);
  const AabbTree tree(face_boxes(far_target));
  const UnitSphereTarget unit_sphere;
  TetMesh m = test::tet_ball(2);
  MoveGuard guard(m, far_target, tree, 0.5, GuardOptions{8});
  WorstTetRelaxation relax;
  relax.floors.min_scaled_jacobian = 0.2;
  relax.floors.min_dihedral_deg = 15;
  relax.max_face_distance = 0.1;
  auto worst_sj = [&] { return mesh_quality(m).scaled_jacobian.min; };

  SECTION("an interior vertex pushed almost onto a face of its star") {
    int v = -1;
    for (int u = 0; u < m.num_vertices() && v < 0; ++u)
      if (!guard.boundary().is_boundary_vertex(u)) v = u;
    REQUIRE(v >= 0);
    // Toward the opposite face of one tet of its star, 95% of the way: that tet turns into a sliver.
    const Tet& t = m.tets[m.vertex_star(v).front()];
    Vec3 face_centroid = Vec3::Zero();
    for (int u : t) if (u != v) face_centroid += m.positions[u] / 3.0;
    const Vec3 target = m.positions[v] + 0.95 * (face_centroid - m.positions[v]);
    guard.move(v, target, TargetCheck::kNone);
    const double dented = worst_sj();
    REQUIRE(dented < 0.2);
    const WorstTetRelaxationStats s = relax_worst_tets(m, guard, unit_sphere, relax);
    CHECK(s.tets_under_floors_before > 0);
    CHECK(s.moves > 0);
    CHECK(s.tets_under_floors_after < s.tets_under_floors_before);
    CHECK(worst_sj() > dented);
    CHECK(all_positive(m));
  }
  SECTION("a boundary vertex slid along T toward a neighbour") {
    const int v = guard.boundary().boundary_vertices().front();
    const int u = guard.boundary().boundary_neighbours(v).front();
    const Vec3 slid = unit_sphere.closest(m.positions[v] + 0.85 * (m.positions[u] - m.positions[v])).point;
    REQUIRE(guard.place(v, slid, TargetCheck::kNone));
    const double dented = worst_sj();
    REQUIRE(dented < 0.2);
    const WorstTetRelaxationStats s = relax_worst_tets(m, guard, unit_sphere, relax);
    CHECK(s.moves > 0);
    CHECK(worst_sj() > dented);
    for (int b : guard.boundary().boundary_vertices()) CHECK(unit_sphere.closest(m.positions[b]).distance < 1e-9);
    CHECK(all_positive(m));
  }
  SECTION("nothing moves when no tet is under the floors") {
    const std::vector<Vec3> before = m.positions;
    relax.floors.min_scaled_jacobian = 1e-3;
    relax.floors.min_dihedral_deg = 0.1;
    const WorstTetRelaxationStats s = relax_worst_tets(m, guard, unit_sphere, relax);
    CHECK(s.tets_under_floors_before == 0);
    CHECK(s.moves == 0);
    CHECK(m.positions == before);
  }
}

// The unit sphere with a bump: points within 30 degrees of `peak` have their closest point at radius `height`.
struct BumpedSphereTarget : ClosestPointQuery {
  Vec3 peak;
  double height = 1;
  double radius_rad = M_PI / 6;  // the bump's angular radius
  ClosestPoint closest(const Vec3& p) const override {
    const Vec3 u = p / p.norm();
    const double r = u.dot(peak) > std::cos(radius_rad) ? height : 1.0;
    ClosestPoint c;
    c.point = r * u;
    c.distance = std::abs(p.norm() - r);
    c.face = 0;
    return c;
  }
  ClosestPoint closest_within(const Vec3& p, double) const override { return closest(p); }
};

// The tet ball (min scaled Jacobian 0.408) under a guard whose T is far away; reach_target's tests
// give it their own bumped target.
struct BallForReachTarget {
  const TriMesh far_target = sphere_surface(100);
  const AabbTree tree{face_boxes(far_target)};
  NoSmoothing no_smoothing;
  TetMesh m = test::tet_ball(2);
  MoveGuard guard{m, far_target, tree, 0.5, GuardOptions{8}};
  // A copy of the ball as it is now, after reach_target toward `target` with `o`.
  TetMesh reached_copy(const ClosestPointQuery& target, const ReachTargetOptions& o) {
    TetMesh copy = m;
    MoveGuard copy_guard(copy, far_target, tree, 0.5, GuardOptions{8});
    reach_target(copy, copy_guard, target, no_smoothing, o);
    return copy;
  }
};

TEST_CASE("a boundary vertex left short of T merges into a neighbour on T where the new tets keep the floors", "[advance]") {
  BallForReachTarget ball;
  TetMesh& m = ball.m;
  MoveGuard& guard = ball.guard;
  const UnitSphereTarget unit_sphere;
  const int v = guard.boundary().boundary_vertices().front();
  REQUIRE(guard.move(v, 0.8 * m.positions[v], TargetCheck::kNone) == MoveOutcome::kAccepted);
  const std::vector<double> chords_before = face_centroid_distances(m, unit_sphere);
  const double worst_chord = *std::max_element(chords_before.begin(), chords_before.end());
  StragglerCollapse o;
  o.reach = 0.1;  // v is 0.2 from T, every other vertex on it
  o.relaxation.max_face_distance = 0.3;
  o.relaxation.floors.min_scaled_jacobian = 0.05;
  const int tets_before = m.num_live_tets();

  SECTION("merged, leaving every boundary vertex on T and every tet above the floor") {
    const StragglerCollapseStats s = collapse_stragglers(m, guard, unit_sphere, o);
    CHECK(s.stragglers == 1);
    CHECK(s.collapsed == 1);
    CHECK(m.vertex_tet[v] == kNoTet);
    CHECK(m.num_live_tets() < tets_before);
    m.compact();
    REQUIRE(m.check_invariants().ok);
    CHECK(all_positive(m));
    CHECK(mesh_quality(m).scaled_jacobian.min >= o.relaxation.floors.min_scaled_jacobian);
    for (int u = 0; u < m.num_vertices(); ++u)
      if (m.is_boundary_vertex(u)) CHECK(unit_sphere.closest(m.positions[u]).distance < 1e-9);
    const std::vector<double> chords = face_centroid_distances(m, unit_sphere);
    CHECK(*std::max_element(chords.begin(), chords.end()) <= o.relaxation.max_face_distance);
  }
  SECTION("never leaves a tet around it worse than the worst one there was when the floors are out of reach") {
    const double worst_before = mesh_quality(m).scaled_jacobian.min;
    o.relaxation.floors.min_scaled_jacobian = 0.99;  // no tet reaches it
    collapse_stragglers(m, guard, unit_sphere, o);
    m.compact();
    REQUIRE(m.check_invariants().ok);
    CHECK(mesh_quality(m).scaled_jacobian.min >= worst_before);
  }
  SECTION("left alone where the merged faces would stray from T") {
    o.relaxation.max_face_distance = 0.5 * worst_chord;  // tighter than the ball's own chords
    const StragglerCollapseStats s = collapse_stragglers(m, guard, unit_sphere, o);
    CHECK(s.collapsed == 0);
    CHECK(s.refused_distance == 1);
    CHECK(m.num_live_tets() == tets_before);
  }
}

TEST_CASE("a vertex the floored pull leaves short of T reaches it when the tets around it are relaxed", "[advance]") {
  BallForReachTarget ball;
  TetMesh& m = ball.m;
  // T bulges 15% out over one boundary vertex (found by trying the ball's boundary vertices in order:
  // for this one the floor 0.4 stops the plain pull short of T).
  const int v = ball.guard.boundary().boundary_vertices()[14];
  BumpedSphereTarget bump;
  bump.peak = m.positions[v].normalized();
  bump.height = 1.15;
  ReachTargetOptions o;
  o.pull.min_distance = 0.05;
  o.pull.min_scaled_jacobian = 0.4;
  o.rounds = 2;
  o.relax_face_distance = 0.1;
  REQUIRE(bump.closest(ball.reached_copy(bump, o).positions[v]).distance > 0.05);

  o.relax_stragglers = true;
  const ReachTargetStats s = reach_target(m, ball.guard, bump, ball.no_smoothing, o);
  CHECK(s.relaxed_pulls > 0);
  CHECK(bump.closest(m.positions[v]).distance <= 0.05);
  CHECK(all_positive(m));
  REQUIRE(m.check_invariants().ok);
  CHECK(mesh_quality(m).scaled_jacobian.min >= 0.4);
}

// Two bumps of the unit sphere (the first wins where they overlap).
struct TwoBumpsTarget : ClosestPointQuery {
  BumpedSphereTarget first, second;
  ClosestPoint closest(const Vec3& p) const override {
    const Vec3 u = p / p.norm();
    return (u.dot(first.peak) > std::cos(first.radius_rad) ? first : second).closest(p);
  }
  ClosestPoint closest_within(const Vec3& p, double) const override { return closest(p); }
};

TEST_CASE("a straggler's reach is its local length in the mesh as it is after an earlier try was put back", "[advance]") {
  BallForReachTarget ball;
  TetMesh& m = ball.m;
  // Half the global length everywhere, among other per-vertex arrays (as in a run): putting a failed
  // try back reassigns them all, and a sizing read through the arrays of before would see another.
  m.vertex_attributes.get_or_add("active", 0.0);
  m.vertex_attributes.get_or_add("front", 0.0);
  m.vertex_attributes.get_or_add(kSizeScaleAttribute, 0.5);
  const std::vector<int> boundary = ball.guard.boundary().boundary_vertices();
  // The first vertex (in the order the stragglers are tried) far from the straggler of the test
  // above gets a bump so high that its try fails the floors and is put back.
  const int late = boundary[14];
  int early = -1;
  for (int k = 0; k < 14 && early < 0; ++k)
    if (m.positions[boundary[k]].normalized().dot(m.positions[late].normalized()) < 0) early = boundary[k];
  REQUIRE(early >= 0);
  TwoBumpsTarget target;
  target.first.peak = m.positions[early].normalized();
  target.first.height = 2.0;
  target.second.peak = m.positions[late].normalized();
  target.second.height = 1.2;
  ReachTargetOptions o;
  o.pull.min_distance = 0.2;
  o.pull.min_scaled_jacobian = 0.4;
  o.rounds = 1;
  o.relax_face_distance = 0.1;
  // The floored pull leaves it beyond its reach (0.2 x 0.5) but within the global one.
  const double left = target.closest(ball.reached_copy(target, o).positions[late]).distance;
  REQUIRE(left > 0.1);
  REQUIRE(left <= 0.2);

  o.relax_stragglers = true;
  reach_target(m, ball.guard, target, ball.no_smoothing, o);
  CHECK(target.closest(m.positions[early]).distance > 0.2);  // its try was put back
  CHECK(target.closest(m.positions[late]).distance <= 0.1);
  REQUIRE(m.check_invariants().ok);
  CHECK(mesh_quality(m).scaled_jacobian.min >= 0.4);
}

// Boundary faces of m whose centroid is farther than `distance` from `target`.
int faces_away(const TetMesh& m, const ClosestPointQuery& target, double distance) {
  int n = 0;
  for (const BoundaryFace& f : m.boundary_faces()) {
    const std::array<int, 3> t = m.face_vertices(f.tet, f.local);
    if (target.closest((m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]) / 3.0).distance > distance) ++n;
  }
  return n;
}

TEST_CASE("a boundary face whose middle the floored split leaves away from T reaches it when the tets around the new vertex are relaxed", "[advance]") {
  BallForReachTarget ball;
  TetMesh& m = ball.m;
  // A narrow bump of T (7 degrees, 10% high) over the middle of boundary edge 13-108, clear of every
  // vertex (found by trying the ball's boundary edges in order: for this one the floor 0.4 refuses
  // the split of the edge onto T).
  BumpedSphereTarget bump;
  bump.peak = (0.5 * (m.positions[13] + m.positions[108])).normalized();
  bump.height = 1.1;
  bump.radius_rad = 0.12;
  for (int v : ball.guard.boundary().boundary_vertices()) REQUIRE(bump.closest(m.positions[v]).distance < 1e-12);
  ReachTargetOptions o;
  o.pull.min_distance = 0.05;
  o.pull.min_scaled_jacobian = 0.4;
  o.rounds = 2;
  o.face_distance = 0.1;
  o.relax_face_distance = 0.3;
  REQUIRE(faces_away(m, bump, o.face_distance) > 0);
  REQUIRE(faces_away(ball.reached_copy(bump, o), bump, o.face_distance) > 0);

  o.relax_stragglers = true;
  const ReachTargetStats s = reach_target(m, ball.guard, bump, ball.no_smoothing, o);
  CHECK(s.relaxed_splits > 0);
  CHECK(faces_away(m, bump, o.face_distance) == 0);
  CHECK(all_positive(m));
  REQUIRE(m.check_invariants().ok);
  CHECK(mesh_quality(m).scaled_jacobian.min >= 0.4);
}

TEST_CASE("the corners of a face away from T that are off T, but nearer than the pull reaches, go onto it before the face is split", "[advance]") {
  BallForReachTarget ball;
  TetMesh& m = ball.m;
  // T is raised 8% over boundary face 0 and the vertices around it: its corners sit 0.08 from T,
  // inside the pull's min_distance (so the pull leaves them), and its middle beyond face_distance.
  const std::array<int, 3> face = m.face_vertices(m.boundary_faces()[0].tet, m.boundary_faces()[0].local);
  const Vec3 middle = (m.positions[face[0]] + m.positions[face[1]] + m.positions[face[2]]) / 3.0;
  BumpedSphereTarget bump;
  bump.peak = middle.normalized();
  bump.height = 1.08;
  double widest = 0;
  for (int u : face) widest = std::max(widest, std::acos(m.positions[u].normalized().dot(bump.peak)));
  bump.radius_rad = widest + 0.05;
  ReachTargetOptions o;
  o.pull.min_distance = 0.1;
  o.pull.min_scaled_jacobian = 0.3;
  o.rounds = 0;  // no floored pulls or splits: the second tries alone
  o.face_distance = 0.1;
  o.relax_face_distance = 0.3;
  o.relax_stragglers = true;
  for (int u : face) REQUIRE(bump.closest(m.positions[u]).distance == Approx(0.08));
  REQUIRE(bump.closest(middle).distance > o.face_distance);
  // Without the corner pulls nothing brings them nearer.
  const TetMesh without = ball.reached_copy(bump, o);
  for (int u : face) REQUIRE(bump.closest(without.positions[u]).distance == Approx(0.08));

  o.corner_distance = 0.02;
  const ReachTargetStats s = reach_target(m, ball.guard, bump, ball.no_smoothing, o);
  CHECK(s.relaxed_pulls > 0);
  int pulled = 0;
  for (int u : face) pulled += bump.closest(m.positions[u]).distance <= 0.04;
  CHECK(pulled == 3);
  CHECK(faces_away(without, bump, o.face_distance) > 0);
  CHECK(faces_away(m, bump, o.face_distance) == 0);
  CHECK(all_positive(m));
  REQUIRE(m.check_invariants().ok);
  CHECK(mesh_quality(m).scaled_jacobian.min >= 0.3);
}
