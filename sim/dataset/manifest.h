#pragma once

#include <filesystem>
#include <string>

namespace dve::dataset {

/// The file every complete export holds, written last: one line per file, "<sha256>  <path>"
/// relative to the dataset folder, sorted by path (`sha256sum -c manifest.sha256` checks it).
inline constexpr const char* kManifestFile = "manifest.sha256";

/// SHA-256 of a file's bytes, lower-case hex. Throws DatasetError when it cannot be read.
std::string Sha256OfFile(const std::filesystem::path& path);
/// Writes kManifestFile over every regular file below `dir`. Returns the number of files.
int WriteManifest(const std::filesystem::path& dir);

}  // namespace dve::dataset
