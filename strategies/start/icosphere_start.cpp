#include "strategies/start/icosphere_start.h"

#include <cmath>
#include <map>

namespace advol {

IcosphereOptions IcosphereOptions::read(JsonOptions& in) {
  IcosphereOptions o;
  o.level = in.integer("level", o.level, 0, 5);
  o.scale = in.number("scale", o.scale, 1e-3, 1.0);
  return o;
}

TriMesh unit_icosphere(int level) {
  TriMesh s;
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const double raw[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                             {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : raw) s.vertices.push_back(Vec3(p[0], p[1], p[2]).normalized());
  s.faces = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
             {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
             {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      s.vertices.push_back((s.vertices[a] + s.vertices[b]).normalized());
      return midpoint[key] = static_cast<int>(s.vertices.size()) - 1;
    };
    std::vector<Tri> finer;
    for (const auto& f : s.faces) {
      const int ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      finer.push_back({f[0], ab, ca});
      finer.push_back({f[1], bc, ab});
      finer.push_back({f[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    s.faces.swap(finer);
  }
  return s;
}

TetMesh IcosphereStart::build(const Vec3& centre, double bbox_diagonal) const {
  const TriMesh sphere = unit_icosphere(options_.level);
  // A sphere of radius r has bbox diagonal 2*sqrt(3)*r; the icosphere's box is a little smaller,
  // so measure it.
  const double unit_diagonal = sphere.bbox_diagonal();
  const double radius = options_.scale * bbox_diagonal / unit_diagonal;
  TetMesh m;
  for (const auto& p : sphere.vertices) m.add_vertex(centre + radius * p);
  const int c = m.add_vertex(centre);
  // kTetFace[0] = {1,2,3} is the outward face of a positive tet, so (c, a, b, e) with the outward
  // surface face (a, b, e) is positive.
  for (const auto& f : sphere.faces) m.add_tet({c, f[0], f[1], f[2]});
  m.rebuild_adjacency();
  return m;
}

}  // namespace advol
