#pragma once

// Reading what a study folder holds, for the study tests.
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace dve::testing {

/// A file's bytes ("" when it cannot be read).
inline std::string ReadBytes(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

/// The result.json of every run of a study folder, by its path relative to the folder.
inline std::map<std::string, std::string> StudyResults(const std::string& dir) {
  std::map<std::string, std::string> results;
  if (!std::filesystem::exists(dir + "/runs")) return results;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir + "/runs")) {
    if (entry.path().filename() == "result.json") {
      results[std::filesystem::relative(entry.path(), dir).string()] = ReadBytes(entry.path());
    }
  }
  return results;
}

}  // namespace dve::testing
