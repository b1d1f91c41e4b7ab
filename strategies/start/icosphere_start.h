#pragma once
// Start shape "icosphere": a ball of tets, each joining the centre to one face of an icosahedron
// subdivided `level` times and pushed onto the sphere.
#include <nlohmann/json.hpp>

#include "core/interfaces/mesh_strategies.h"
#include "core/io/json_options.h"

namespace advol {

struct IcosphereOptions {
  int level = 1;        // 0: 20 tets, 1: 80, 2: 320, ...
  double scale = 1.0;   // bbox diagonal = scale * D(seed)
  static IcosphereOptions read(JsonOptions& in);
  nlohmann::json to_json() const { return {{"level", level}, {"scale", scale}}; }
};

class IcosphereStart : public StartShape {
 public:
  explicit IcosphereStart(IcosphereOptions o) : options_(o) {}
  TetMesh build(const Vec3& centre, double bbox_diagonal) const override;

 private:
  IcosphereOptions options_;
};

// The unit icosphere surface (radius 1, outward faces) after `level` 1-to-4 subdivisions.
TriMesh unit_icosphere(int level);

}  // namespace advol
