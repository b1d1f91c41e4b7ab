#pragma once
// Start shape "single_tet": one regular tet centred at the seed.
#include <nlohmann/json.hpp>

#include "core/interfaces/mesh_strategies.h"
#include "core/io/json_options.h"

namespace advol {

struct SingleTetOptions {
  double scale = 1.0;  // bbox diagonal = scale * D(seed)
  static SingleTetOptions read(JsonOptions& in);
  nlohmann::json to_json() const { return {{"scale", scale}}; }
};

class SingleTetStart : public StartShape {
 public:
  explicit SingleTetStart(SingleTetOptions o) : options_(o) {}
  TetMesh build(const Vec3& centre, double bbox_diagonal) const override;

 private:
  SingleTetOptions options_;
};

}  // namespace advol
