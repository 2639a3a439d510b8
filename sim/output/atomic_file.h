#pragma once

#include <filesystem>
#include <string>
#include <string_view>

/// Result files that appear whole or not at all. A writer that fails (full disk, file-size
/// limit, a killed process) leaves either the previous result or a name ending in `.partial`,
/// never a shorter file under the result's own name.
namespace dve {

/// `path` with ".partial" before its extension (run/x.png -> run/x.partial.png; tools that pick
/// a format by the extension still see it).
std::filesystem::path PartialPath(const std::filesystem::path& path);

/// Writes `content` to PartialPath(path), closes it and checks every step, then renames it to
/// `path`. Throws std::runtime_error "cannot write 'path': <reason>" (e.g. "File too large", "No
/// space left on device"); the partial file is removed.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view content);

/// Renames a finished PartialPath(path) to `path`; throws as WriteFileAtomically.
void CommitPartialFile(const std::filesystem::path& path);

/// A result folder that appears complete or not at all. Writers fill staging()
/// (`<path>.partial`, made anew); Commit() renames it to `path`, replacing a previous result
/// there. Without Commit() the staging folder is removed, so a failed run leaves nothing.
class StagedDirectory {
 public:
  /// `marker_file` is a file every complete result holds (a run's report.json): an existing
  /// `path` that is neither empty nor holds it is someone else's folder and is refused
  /// (std::runtime_error naming it), before anything is written.
  StagedDirectory(std::filesystem::path path, std::string marker_file);
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  const std::filesystem::path& path() const { return path_; }
  const std::filesystem::path& staging() const { return staging_; }

  /// Publishes the staging folder as `path`. Throws std::runtime_error when it holds no
  /// marker file or cannot be renamed.
  void Commit();

 private:
  std::filesystem::path path_;
  std::filesystem::path staging_;
  std::string marker_file_;
  bool committed_ = false;
};

}  // namespace dve
