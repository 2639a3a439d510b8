#include "sim/eval/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace dve {

std::string TemporaryPathFor(const std::string& path) {
  return path + ".partial." + std::to_string(::getpid());
}

void WriteFileAtomically(const std::string& path, const std::string& text) {
  const std::string temporary = TemporaryPathFor(path);
  const auto fail = [&](const char* what) {
    const std::string reason = std::strerror(errno);
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot write '" + path + "' (" + what + ": " + reason + ")");
  };
  // A write beyond `ulimit -f` raises SIGXFSZ, which would kill the process before it could
  // say why; ignored, the write fails with EFBIG instead.
  std::signal(SIGXFSZ, SIG_IGN);
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr) fail("open");
  const bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size();
  const bool flushed = std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;
  if (std::fclose(file) != 0 || !written || !flushed) fail("write");
  if (std::rename(temporary.c_str(), path.c_str()) != 0) fail("rename");
}

}  // namespace dve
