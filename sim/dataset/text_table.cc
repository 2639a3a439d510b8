#include "sim/dataset/text_table.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "sim/dataset/dataset.h"

namespace dve::dataset {
namespace {

std::string Trim(const std::string& s) {
  const std::size_t begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  return s.substr(begin, s.find_last_not_of(" \t\r") - begin + 1);
}

bool IsDigits(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

TableReader::TableReader(const std::filesystem::path& path, std::string label, char delimiter)
    : file_(path), label_(std::move(label)), delimiter_(delimiter) {
  if (!file_.is_open() || std::filesystem::is_directory(path)) {
    throw DatasetError(label_ + ": cannot open the file (" + path.string() + ")");
  }
}

bool TableReader::Next() {
  std::string text;
  while (std::getline(file_, text)) {
    ++line_;
    text = Trim(text);
    if (text.empty() || text[0] == '#') continue;
    fields_.clear();
    std::size_t begin = 0;
    while (true) {
      const std::size_t end = text.find(delimiter_, begin);
      const std::string field = Trim(text.substr(begin, end - begin));
      // Runs of spaces separate one pair of fields in space-separated lists.
      if (!(delimiter_ == ' ' && field.empty())) fields_.push_back(field);
      if (end == std::string::npos) break;
      begin = end + 1;
    }
    return true;
  }
  if (file_.bad()) throw DatasetError(label_ + ": read error after line " + std::to_string(line_));
  return false;
}

void TableReader::ExpectColumns(std::size_t count) const {
  if (fields_.size() != count) {
    Fail("expected " + std::to_string(count) + (delimiter_ == ',' ? " comma" : " space") +
         "-separated columns, got " + std::to_string(fields_.size()) +
         " (a truncated or malformed row)");
  }
}

TimeNs TableReader::Nanoseconds(std::size_t column) const {
  const std::string& s = Text(column);
  if (!IsDigits(s)) Fail("column " + std::to_string(column + 1) + ": '" + s +
                         "' is not a timestamp in whole nanoseconds");
  errno = 0;
  const long long value = std::strtoll(s.c_str(), nullptr, 10);
  if (errno == ERANGE) Fail("column " + std::to_string(column + 1) + ": timestamp out of range");
  return value;
}

TimeNs TableReader::Seconds(std::size_t column) const {
  const std::string& s = Text(column);
  const std::size_t dot = s.find('.');
  const std::string whole = s.substr(0, dot);
  std::string fraction = dot == std::string::npos ? "" : s.substr(dot + 1);
  if (!IsDigits(whole) || (dot != std::string::npos && !IsDigits(fraction)) ||
      fraction.size() > 9 || whole.size() > 10) {
    Fail("column " + std::to_string(column + 1) + ": '" + s +
         "' is not a timestamp in seconds (up to 9 decimals)");
  }
  fraction.resize(9, '0');
  // Ten digits of seconds can exceed int64 nanoseconds (about 9.22e9 s): refuse, never wrap.
  const long long seconds = std::stoll(whole);
  const long long nanos = std::stoll(fraction);
  if (seconds > (std::numeric_limits<TimeNs>::max() - nanos) / kNsPerSecond) {
    Fail("column " + std::to_string(column + 1) + ": timestamp '" + s +
         "' s is out of range (beyond int64 nanoseconds)");
  }
  return seconds * kNsPerSecond + nanos;
}

double TableReader::Real(std::size_t column) const {
  const std::string& s = Text(column);
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) {
    Fail("column " + std::to_string(column + 1) + ": '" + s + "' is not a number");
  }
  if (!std::isfinite(value) || errno == ERANGE) {
    Fail("column " + std::to_string(column + 1) + ": '" + s + "' is not a finite number");
  }
  return value;
}

void TableReader::ExpectIncreasing(TimeNs t) {
  if (has_last_ && t <= last_) {
    Fail("timestamps must increase: " + std::to_string(t) + " ns after " +
         std::to_string(last_) + " ns");
  }
  has_last_ = true;
  last_ = t;
}

void TableReader::Fail(const std::string& problem) const {
  throw DatasetError(where() + ": " + problem);
}

}  // namespace dve::dataset
