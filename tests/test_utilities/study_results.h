#pragma once

// Reading what a study folder holds, for the study tests.
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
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

/// How the runs of one study cell (runs/cell_NNN) ended, from their result.json.
struct CellOutcomes {
  int runs = 0;
  int passed = 0;           ///< outcome pass: every criterion met
  int reached_the_end = 0;  ///< outcome pass or criteria_missed
  /// Mean of metrics.track_audit_off_share over the runs that have it; NaN when none does.
  double mean_track_audit_off_share = std::numeric_limits<double>::quiet_NaN();
};

inline CellOutcomes ReadCellOutcomes(const std::filesystem::path& cell_dir) {
  CellOutcomes cell;
  double audit_sum = 0.0;
  int audited = 0;
  for (const auto& entry : std::filesystem::directory_iterator(cell_dir)) {
    if (!entry.is_directory()) continue;
    const nlohmann::json result = nlohmann::json::parse(ReadBytes(entry.path() / "result.json"));
    ++cell.runs;
    const std::string outcome = result["outcome"];
    cell.passed += outcome == "pass";
    if (outcome == "pass" || outcome == "criteria_missed") ++cell.reached_the_end;
    const nlohmann::json& off_share = result["metrics"]["track_audit_off_share"];
    if (off_share.is_number()) {
      audit_sum += off_share.get<double>();
      ++audited;
    }
  }
  if (audited > 0) cell.mean_track_audit_off_share = audit_sum / audited;
  return cell;
}

}  // namespace dve::testing
