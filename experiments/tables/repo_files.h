#pragma once
// Files of the source tree the tool needs at run time (the published thesis values, the report
// script). The tree is found from ADVOL_SOURCE_DIR if set, else from where this file was compiled.
#include <string>

namespace advol {

std::string repo_root();
// repo_root() + "/" + relative.
std::string repo_file(const std::string& relative);

}  // namespace advol
