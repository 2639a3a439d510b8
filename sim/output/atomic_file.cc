#include "sim/output/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace dve {
namespace {

std::runtime_error CannotWrite(const std::filesystem::path& path, int error_number) {
  return std::runtime_error("cannot write '" + path.string() + "': " +
                            std::strerror(error_number));
}

bool IsEmptyDirectory(const std::filesystem::path& path) {
  std::error_code error;
  return std::filesystem::is_directory(path, error) &&
         std::filesystem::directory_iterator(path, error) == std::filesystem::directory_iterator();
}

}  // namespace

std::filesystem::path PartialPath(const std::filesystem::path& path) {
  std::filesystem::path partial = path;
  partial.replace_extension(".partial" + path.extension().string());
  return partial;
}

void WriteFileAtomically(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path partial = PartialPath(path);
  std::FILE* file = std::fopen(partial.c_str(), "wb");
  if (file == nullptr) throw CannotWrite(path, errno);
  const bool written = std::fwrite(content.data(), 1, content.size(), file) == content.size() &&
                       std::fflush(file) == 0;
  const int write_error = errno;
  // The data reaches the file system only at fclose for a buffered stream: check it too.
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    const int error_number = written ? errno : write_error;
    std::remove(partial.c_str());
    throw CannotWrite(path, error_number);
  }
  CommitPartialFile(path);
}

void CommitPartialFile(const std::filesystem::path& path) {
  const std::filesystem::path partial = PartialPath(path);
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    const int error_number = errno;
    std::remove(partial.c_str());
    throw CannotWrite(path, error_number);
  }
}

StagedDirectory::StagedDirectory(std::filesystem::path path, std::string marker_file)
    : path_(std::move(path)), marker_file_(std::move(marker_file)) {
  if (path_.filename().empty()) path_ = path_.parent_path();  // "runs/x/" names runs/x
  staging_ = path_;
  staging_ += ".partial";
  std::error_code error;
  if (std::filesystem::exists(path_, error) && !IsEmptyDirectory(path_) &&
      !std::filesystem::is_regular_file(path_ / marker_file_, error)) {
    throw std::runtime_error("output folder '" + path_.string() +
                             "' exists and is not a previous result (it has no " +
                             marker_file_ + "): choose another one or remove it");
  }
  // A staging folder left by a killed run is garbage by definition.
  std::filesystem::remove_all(staging_, error);
  if (!std::filesystem::create_directories(staging_, error)) {
    throw std::runtime_error("cannot create the output folder '" + staging_.string() +
                             "': " + error.message());
  }
}

StagedDirectory::~StagedDirectory() {
  if (committed_) return;
  std::error_code ignored;
  std::filesystem::remove_all(staging_, ignored);
}

void StagedDirectory::Commit() {
  if (!std::filesystem::is_regular_file(staging_ / marker_file_)) {
    throw std::runtime_error("output folder '" + path_.string() + "' is incomplete: no " +
                             marker_file_ + " was written");
  }
  std::error_code error;
  // A previous result is moved aside first: rename(2) replaces only an empty folder.
  std::filesystem::path previous = path_;
  previous += ".previous";
  std::filesystem::remove_all(previous, error);
  if (std::filesystem::exists(path_, error)) std::filesystem::rename(path_, previous, error);
  if (!error) std::filesystem::rename(staging_, path_, error);
  if (error) {
    throw std::runtime_error("cannot publish the output folder '" + path_.string() + "': " +
                             error.message());
  }
  committed_ = true;
  std::filesystem::remove_all(previous, error);
}

}  // namespace dve
