// libFuzzer target: read_tet_mesh on arbitrary bytes as a .vtu file, then what `advol quality` does
// with the mesh (quality measures) and the invariant check.
#include "core/io/tet_mesh_reader.h"
#include "core/quality/mesh_quality.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return advol::fuzz::expect_only_input_errors([&] {
    const advol::TetMesh mesh = advol::read_tet_mesh_from_bytes("fuzz.vtu", advol::fuzz::bytes_of(data, size));
    (void)advol::mesh_quality(mesh);
    (void)mesh.check_invariants(-10000);  // any topology: the file need not be a ball
  });
}
