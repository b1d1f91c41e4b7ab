// libFuzzer target: the surface of a Medit .mesh (tet boundary or Triangles) on arbitrary bytes, then
// the surface check on what it read.
#include "core/io/medit_reader.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return advol::fuzz::expect_only_input_errors([&] {
    advol::fuzz::validate(advol::read_medit_surface_from_bytes("fuzz.mesh", advol::fuzz::bytes_of(data, size)));
  });
}
