#pragma once

#include <string>

namespace dve {

/// Writes `text` to `path` so that `path` either keeps what it held or holds all of `text`: the
/// bytes go to a temporary file beside it (same folder, so the same filesystem), which is
/// flushed, closed and renamed over `path`. Throws std::runtime_error naming the path and the
/// system's reason (a full disk, a file-size limit) and removes the temporary file.
void WriteFileAtomically(const std::string& path, const std::string& text);

/// The name a file is written under before WriteFileAtomically renames it: a reader that
/// lists a folder can tell it from a finished file.
std::string TemporaryPathFor(const std::string& path);

}  // namespace dve
