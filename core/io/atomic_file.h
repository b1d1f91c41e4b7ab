#pragma once
// Writes a result so that a crash never leaves a half-written file under its final name:
// the bytes go to a temporary file in the same folder, which is renamed over the target at the end.
#include <functional>
#include <ostream>
#include <string>

namespace advol {

// Calls write(stream) on a temporary sibling of `path`, flushes, fsyncs and renames it to `path`.
// On any failure the temporary is removed, `path` is left as it was, and InputError is thrown.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace advol
