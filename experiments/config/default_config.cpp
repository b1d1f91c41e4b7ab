#include "experiments/config/default_config.h"

#include "experiments/config/mesh_config.h"

namespace advol {
namespace {
#include "default_config.inc"
}  // namespace

nlohmann::json default_mesh_config_json() { return parse_json_text("configs/default.json (built in)", kDefaultConfigText); }

}  // namespace advol
