#pragma once

// YAML archives that read and write config structs through their Serialize(Archive&) member
// (estimator/core/config.h). Strict: an unknown key, a duplicate key, a wrong type or a value
// that does not fit its field is an error naming the file, the line and the dotted key path.
// Only sim/scenario includes this header; nothing else in the project sees yaml-cpp.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace dve::yaml {

/// Where a key was found, and the errors met so far. Shared by the archives of one document.
struct ReadContext {
  std::string file;                          ///< file name used in messages
  std::map<std::string, int> key_lines;      ///< dotted key path -> 1-based line
  /// (line, "file:line: path: problem"); the loader sorts them into document order.
  std::vector<std::pair<int, std::string>> errors;

  void AddError(int line, const std::string& path, const std::string& problem);
};

template <class T, class = void>
struct IsConfigStruct : std::false_type {};
template <class T>
struct IsConfigStruct<T, std::void_t<decltype(std::declval<T&>().Validate())>> : std::true_type {};

template <class T>
struct IsVector : std::false_type {};
template <class T>
struct IsVector<std::vector<T>> : std::true_type {};

int LineOf(const YAML::Node& node);
std::string JoinPath(const std::string& parent, const std::string& key);
const char* KindOf(const YAML::Node& node);
/// The closest of `candidates` to `key` by edit distance, or "" when none is close.
std::string ClosestKey(const std::string& key, const std::vector<std::string>& candidates);

/// A mapping key as its text (a null key reads as "null", as yaml-cpp spells it); false, with
/// `problem`, for a key that is itself a list or a mapping (YAML's `? [a, b]: x`).
bool ReadKey(const YAML::Node& key_node, std::string& key, std::string& problem);
bool ReadScalar(const YAML::Node& node, double& value, std::string& problem);
bool ReadScalar(const YAML::Node& node, bool& value, std::string& problem);
bool ReadScalar(const YAML::Node& node, std::string& value, std::string& problem);
bool ReadScalar(const YAML::Node& node, int& value, std::string& problem);
bool ReadScalar(const YAML::Node& node, std::int64_t& value, std::string& problem);
bool ReadScalar(const YAML::Node& node, std::uint64_t& value, std::string& problem);

/// Reads one YAML mapping into a config struct.
class ReadArchive {
 public:
  ReadArchive(const YAML::Node& map, std::string path, ReadContext& context);

  /// Reads `key` into `value` when present; an absent key keeps the default.
  template <class T>
  void Field(const char* key, T& value) {
    known_keys_.emplace_back(key);
    const auto it = entries_.find(key);
    if (it == entries_.end()) return;
    const std::string path = JoinPath(path_, key);
    context_.key_lines[path] = it->second.line;
    ReadValue(it->second.value, path, value);
  }

  /// Reports every key of the mapping that no Field call asked for.
  void ReportUnknownKeys();

  /// Reads a whole struct from a mapping node: its fields, then the unknown-key check.
  template <class T>
  static void ReadStruct(const YAML::Node& node, const std::string& path, ReadContext& context,
                         T& value) {
    ReadArchive archive(node, path, context);
    value.Serialize(archive);
    archive.ReportUnknownKeys();
  }

 private:
  struct Entry {
    YAML::Node value;
    int line;
  };

  template <class T>
  void ReadValue(const YAML::Node& node, const std::string& path, T& value) {
    if constexpr (IsConfigStruct<T>::value) {
      if (!node.IsMap()) {
        context_.AddError(LineOf(node), path, std::string("expected a mapping, got ") +
                                                  KindOf(node));
        return;
      }
      ReadStruct(node, path, context_, value);
    } else if constexpr (IsVector<T>::value) {
      if (!node.IsSequence()) {
        context_.AddError(LineOf(node), path, std::string("expected a list, got ") +
                                                  KindOf(node));
        return;
      }
      T items(node.size());
      for (std::size_t i = 0; i < node.size(); ++i) {
        ReadValue(node[i], path + "[" + std::to_string(i) + "]", items[i]);
      }
      value = std::move(items);
    } else if constexpr (std::is_same_v<T, Eigen::Vector3d>) {
      if (!node.IsSequence() || node.size() != 3) {
        context_.AddError(LineOf(node), path, std::string("expected a list of 3 numbers, got ") +
                                                  KindOf(node));
        return;
      }
      for (int i = 0; i < 3; ++i) ReadValue(node[i], path + "[" + std::to_string(i) + "]", value[i]);
    } else {
      std::string problem;
      if (!ReadScalar(node, value, problem)) context_.AddError(LineOf(node), path, problem);
    }
  }

  std::map<std::string, Entry> entries_;
  std::vector<std::string> known_keys_;
  std::string path_;
  ReadContext& context_;
};

/// Writes a config struct as a YAML mapping, in Serialize's field order. Numbers are written in
/// their shortest round-trip form, so reading the output gives back equal values.
class WriteArchive {
 public:
  explicit WriteArchive(YAML::Emitter& out) : out_(out) {}

  template <class T>
  void Field(const char* key, const T& value) {
    out_ << YAML::Key << key << YAML::Value;
    WriteValue(value);
  }

  template <class T>
  static void WriteStruct(YAML::Emitter& out, const T& value) {
    WriteArchive archive(out);
    out << YAML::BeginMap;
    T copy = value;  // Serialize is non-const because the read archive shares it
    copy.Serialize(archive);
    out << YAML::EndMap;
  }

 private:
  template <class T>
  void WriteValue(const T& value) {
    if constexpr (IsConfigStruct<T>::value) {
      WriteStruct(out_, value);
    } else if constexpr (IsVector<T>::value) {
      const bool flow = !IsConfigStruct<typename T::value_type>::value;
      out_ << (flow ? YAML::Flow : YAML::Block) << YAML::BeginSeq;
      for (const auto& item : value) WriteValue(item);
      out_ << YAML::EndSeq;
    } else if constexpr (std::is_same_v<T, Eigen::Vector3d>) {
      out_ << YAML::Flow << YAML::BeginSeq;
      for (int i = 0; i < 3; ++i) WriteValue(value[i]);
      out_ << YAML::EndSeq;
    } else if constexpr (std::is_same_v<T, double>) {
      WriteNumber(value);
    } else if constexpr (std::is_same_v<T, bool>) {
      out_ << (value ? "true" : "false");
    } else if constexpr (std::is_same_v<T, std::string>) {
      out_ << YAML::DoubleQuoted << value;
    } else {
      out_ << value;
    }
  }
  void WriteNumber(double value);

  YAML::Emitter& out_;
};

}  // namespace dve::yaml
