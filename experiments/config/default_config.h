#pragma once
// advol's default config: configs/default.json as it was when this binary was built. `advol mesh`
// without --config runs it, so the tool alone gives the same mesh as the README's command, from any
// directory (a config file still names its own choices; keys it omits keep the thesis's values).
#include <nlohmann/json.hpp>

namespace advol {

nlohmann::json default_mesh_config_json();

}  // namespace advol
