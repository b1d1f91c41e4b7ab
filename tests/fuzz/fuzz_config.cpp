// libFuzzer target: a config as `advol mesh --config` reads it: JSON text (valid or not), the strict
// parse, and the resolved config that is written beside the output.
#include "experiments/config/mesh_config.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return advol::fuzz::expect_only_input_errors([&] {
    const nlohmann::json json = advol::parse_json_text("fuzz.json", advol::fuzz::bytes_of(data, size));
    const advol::MeshConfig config = advol::parse_mesh_config(json);
    (void)config.resolved().dump();
  });
}
