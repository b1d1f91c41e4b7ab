// Same input, config and version give the same mesh, bit for bit, with 1 or 2 threads.
#include <catch2/catch.hpp>

#include "test_support.h"

using advol::test::slurp;

TEST_CASE("advol mesh is deterministic across runs and thread counts", "[mesh][determinism]") {
  advol::test::TempDir dir;
  std::string outputs[3];
  const int threads[3] = {1, 2, 2};
  for (int k = 0; k < 3; ++k) {
    outputs[k] = dir.file("run" + std::to_string(k) + ".mesh");
    const int code = advol::test::run_advol(
        "mesh '" + advol::test::source_path("data/blob.obj") + "' -o '" + outputs[k] + "' --config '" +
            advol::test::source_path("configs/default.json") + "' --set target_edge_length=0.12 --set limits.threads=" +
            std::to_string(threads[k]) + " --quiet",
        dir.file("log" + std::to_string(k) + ".txt"));
    REQUIRE((code == 0 || code == 3));  // converged or stalled: the mesh must be the same either way
  }
  const std::string first = slurp(outputs[0]);
  REQUIRE(first.size() > 1000);
  CHECK(slurp(outputs[1]) == first);
  CHECK(slurp(outputs[2]) == first);
}
