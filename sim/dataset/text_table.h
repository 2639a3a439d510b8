#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "estimator/core/time.h"

namespace dve::dataset {

/// The data lines of a text table (EuRoC's CSV, TUM's space-separated lists), '#' comments and
/// blank lines skipped, each split into fields. Every error names "file:line".
class TableReader {
 public:
  /// `label` names the file in messages (its path inside the dataset). Throws DatasetError when
  /// it cannot be opened.
  TableReader(const std::filesystem::path& path, std::string label, char delimiter);

  /// Moves to the next data line; false at the end.
  bool Next();
  std::string where() const { return label_ + ":" + std::to_string(line_); }
  std::size_t size() const { return fields_.size(); }

  /// Throws unless the line has exactly `count` fields (a truncated or malformed row).
  void ExpectColumns(std::size_t count) const;
  const std::string& Text(std::size_t column) const { return fields_.at(column); }
  /// An integer stamp in nanoseconds (EuRoC).
  TimeNs Nanoseconds(std::size_t column) const;
  /// A decimal stamp in seconds (TUM), to the nanosecond without rounding through a double.
  TimeNs Seconds(std::size_t column) const;
  /// A finite number.
  double Real(std::size_t column) const;
  /// Requires `t` to be later than the previous stamp given here.
  void ExpectIncreasing(TimeNs t);
  [[noreturn]] void Fail(const std::string& problem) const;

 private:
  std::ifstream file_;
  std::string label_;
  char delimiter_;
  int line_ = 0;
  std::vector<std::string> fields_;
  bool has_last_ = false;
  TimeNs last_ = 0;
};

}  // namespace dve::dataset
