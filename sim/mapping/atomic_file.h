#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace dve::mapping {

/// Writes a file through `write` into `path`.partial and renames it to `path` only when every
/// byte is out, so a reader never finds half a map under the final name. Throws
/// std::runtime_error naming the path when the file cannot be written; anything `write` throws
/// passes through. Either way no partial file is left.
void WriteFileAtomically(const std::string& path,
                         const std::function<void(std::ostream&)>& write);

}  // namespace dve::mapping
