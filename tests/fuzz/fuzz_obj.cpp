// libFuzzer target: the OBJ reader on arbitrary bytes, then the surface check on what it read.
#include "core/io/read_formats.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return advol::fuzz::expect_only_input_errors([&] {
    advol::fuzz::validate(advol::read_obj_from_bytes("fuzz.obj", advol::fuzz::bytes_of(data, size)));
  });
}
