#include "core/io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <random>

#include "core/io/input_error.h"

namespace advol {

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  std::random_device rd;
  const std::string tmp = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(rd());
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw file_error(path, "cannot open for writing");
      write(out);
      out.flush();
      if (!out) throw file_error(path, "write failed (disk full?)");
    }
    const int fd = ::open(tmp.c_str(), O_RDONLY);
    if (fd >= 0) { ::fsync(fd); ::close(fd); }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) throw file_error(path, "cannot rename temporary file into place");
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
}

}  // namespace advol
