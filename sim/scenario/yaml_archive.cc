#include "sim/scenario/yaml_archive.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>

#include "estimator/core/config.h"

namespace dve::yaml {
namespace {

std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
    }
  }
  return row[b.size()];
}

// A quoted scalar ("1.0") is a string in YAML, not a number: yaml-cpp tags it "!".
bool IsPlainScalar(const YAML::Node& node) { return node.IsScalar() && node.Tag() != "!"; }

bool RequireScalar(const YAML::Node& node, const char* what, std::string& problem) {
  if (IsPlainScalar(node)) return true;
  problem = std::string("expected ") + what + ", got " + KindOf(node);
  return false;
}

template <class Int>
bool ReadInteger(const YAML::Node& node, Int& value, const char* what, std::string& problem) {
  if (!RequireScalar(node, what, problem)) return false;
  const std::string& text = node.Scalar();
  const bool is_unsigned = std::is_unsigned_v<Int>;
  if (is_unsigned && !text.empty() && text[0] == '-') {
    problem = std::string("expected ") + what + ", got '" + text + "'";
    return false;
  }
  errno = 0;
  char* end = nullptr;
  const auto parsed = is_unsigned ? static_cast<long double>(std::strtoull(text.c_str(), &end, 10))
                                  : static_cast<long double>(std::strtoll(text.c_str(), &end, 10));
  if (text.empty() || *end != '\0') {
    problem = std::string("expected ") + what + ", got '" + text + "'";
    return false;
  }
  if (errno == ERANGE || parsed < static_cast<long double>(std::numeric_limits<Int>::min()) ||
      parsed > static_cast<long double>(std::numeric_limits<Int>::max())) {
    problem = "value '" + text + "' does not fit " + what;
    return false;
  }
  value = is_unsigned ? static_cast<Int>(std::strtoull(text.c_str(), nullptr, 10))
                      : static_cast<Int>(std::strtoll(text.c_str(), nullptr, 10));
  return true;
}

}  // namespace

void ReadContext::AddError(int line, const std::string& path, const std::string& problem) {
  errors.emplace_back(line, file + ":" + std::to_string(line) + ": " + path + ": " + problem);
}

int LineOf(const YAML::Node& node) { return node.Mark().line + 1; }

std::string JoinPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

const char* KindOf(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return "nothing";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Scalar:
      return node.Tag() == "!" ? "a quoted string" : "a scalar";
  }
  return "an unknown node";
}

std::string ClosestKey(const std::string& key, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, key.size() / 3) + 1;
  for (const std::string& candidate : candidates) {
    const std::size_t distance = EditDistance(key, candidate);
    if (distance < best_distance) {
      best_distance = distance;
      best = candidate;
    }
  }
  return best;
}

bool ReadScalar(const YAML::Node& node, double& value, std::string& problem) {
  if (!RequireScalar(node, "a number", problem)) return false;
  const std::string& text = node.Scalar();
  // YAML 1.2 spellings of the special values; Validate() then rejects them where they make no
  // sense, with a message naming the key.
  if (text == ".nan" || text == ".NaN" || text == ".NAN") {
    value = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  if (text == ".inf" || text == "+.inf" || text == ".Inf" || text == "+.Inf") {
    value = std::numeric_limits<double>::infinity();
    return true;
  }
  if (text == "-.inf" || text == "-.Inf") {
    value = -std::numeric_limits<double>::infinity();
    return true;
  }
  char* end = nullptr;
  const double parsed = std::strtod(text.c_str(), &end);
  // strtod also accepts "nan", "inf" and hex floats; plain YAML numbers are all we take.
  const bool numeric_start = !text.empty() && (std::isdigit(static_cast<unsigned char>(text[0])) ||
                                               text[0] == '-' || text[0] == '+' || text[0] == '.');
  if (!numeric_start || *end != '\0' || text.find_first_of("xXnN") != std::string::npos) {
    problem = "expected a number, got '" + text + "'";
    return false;
  }
  value = parsed;
  return true;
}

bool ReadScalar(const YAML::Node& node, bool& value, std::string& problem) {
  if (!RequireScalar(node, "true or false", problem)) return false;
  const std::string& text = node.Scalar();
  if (text == "true" || text == "True" || text == "TRUE") {
    value = true;
    return true;
  }
  if (text == "false" || text == "False" || text == "FALSE") {
    value = false;
    return true;
  }
  problem = "expected true or false, got '" + text + "'";
  return false;
}

bool ReadKey(const YAML::Node& key_node, std::string& key, std::string& problem) {
  if (key_node.IsNull()) {
    key = "null";
    return true;
  }
  if (!key_node.IsScalar()) {
    problem = std::string("keys must be names, got a key that is ") + KindOf(key_node);
    return false;
  }
  key = key_node.Scalar();
  return true;
}

bool ReadScalar(const YAML::Node& node, std::string& value, std::string& problem) {
  if (!node.IsScalar()) {
    problem = std::string("expected a string, got ") + KindOf(node);
    return false;
  }
  value = node.Scalar();
  return true;
}

bool ReadScalar(const YAML::Node& node, int& value, std::string& problem) {
  return ReadInteger(node, value, "a whole number (32-bit)", problem);
}

bool ReadScalar(const YAML::Node& node, std::int64_t& value, std::string& problem) {
  return ReadInteger(node, value, "a whole number (64-bit)", problem);
}

bool ReadScalar(const YAML::Node& node, std::uint64_t& value, std::string& problem) {
  return ReadInteger(node, value, "a non-negative whole number (64-bit)", problem);
}

ReadArchive::ReadArchive(const YAML::Node& map, std::string path, ReadContext& context)
    : path_(std::move(path)), context_(context) {
  for (const auto& item : map) {
    const YAML::Node& key_node = item.first;
    const int line = LineOf(key_node);
    if (!IsPlainScalar(key_node)) {
      context_.AddError(line, path_.empty() ? "(top level)" : path_,
                        std::string("keys must be plain words, got ") + KindOf(key_node));
      continue;
    }
    const std::string& key = key_node.Scalar();
    const auto [it, inserted] = entries_.emplace(key, Entry{item.second, line});
    if (!inserted) {
      context_.AddError(line, JoinPath(path_, key),
                        "duplicate key (first given on line " + std::to_string(it->second.line) +
                            ")");
    }
  }
}

void ReadArchive::ReportUnknownKeys() {
  for (const auto& [key, entry] : entries_) {
    if (std::find(known_keys_.begin(), known_keys_.end(), key) != known_keys_.end()) continue;
    std::string problem = "unknown key";
    const std::string suggestion = ClosestKey(key, known_keys_);
    if (!suggestion.empty()) problem += " (did you mean '" + suggestion + "'?)";
    context_.AddError(entry.line, JoinPath(path_, key), problem);
  }
}

void WriteArchive::WriteNumber(double value) {
  if (std::isnan(value)) {
    out_ << ".nan";
  } else if (std::isinf(value)) {
    out_ << (value > 0 ? ".inf" : "-.inf");
  } else {
    out_ << FormatValue(value);
  }
}

}  // namespace dve::yaml
