#include "sim/mapping/atomic_file.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace dve::mapping {

void WriteFileAtomically(const std::string& path,
                         const std::function<void(std::ostream&)>& write) {
  const std::string partial = path + ".partial";
  try {
    std::ofstream file(partial, std::ios::binary | std::ios::trunc);
    if (!file) throw std::runtime_error(path + ": cannot open " + partial + " for writing");
    write(file);
    file.close();
    if (!file) throw std::runtime_error(path + ": write failed (disk full?)");
  } catch (...) {
    std::remove(partial.c_str());
    throw;
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    std::remove(partial.c_str());
    throw std::runtime_error(path + ": cannot rename " + partial + " to it");
  }
}

}  // namespace dve::mapping
