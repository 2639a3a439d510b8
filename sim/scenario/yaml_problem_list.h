#pragma once

// The problems a strict reader of one YAML file (a study, a benchmark set) collects as it goes,
// each "file:line: key.path: problem", thrown together as one ScenarioError at the end.
#include <string>
#include <utility>
#include <vector>

#include "sim/scenario/scenario_yaml.h"
#include "sim/scenario/yaml_archive.h"

namespace dve::yaml {

class ProblemList {
 public:
  explicit ProblemList(std::string file) : file_(std::move(file)) {}

  void Fail(const YAML::Node& node, const std::string& path, const std::string& problem) {
    const int line = node.IsDefined() ? LineOf(node) : 1;
    problems_.push_back(file_ + ":" + std::to_string(line) + ": " +
                        (path.empty() ? "" : path + ": ") + problem);
  }

  void Unknown(const YAML::Node& key_node, const std::string& parent, const std::string& key,
               const std::vector<std::string>& known) {
    const std::string near = ClosestKey(key, known);
    Fail(key_node, JoinPath(parent, key),
         "unknown key" + (near.empty() ? std::string() : " (did you mean '" + near + "'?)"));
  }

  // The text of a mapping key; a list or mapping as a key is reported, and the entry skipped.
  bool Key(const YAML::Node& key_node, const std::string& parent, std::string& key) {
    std::string problem;
    if (ReadKey(key_node, key, problem)) return true;
    Fail(key_node, parent, problem);
    return false;
  }

  template <class T>
  bool Scalar(const YAML::Node& node, const std::string& path, T& value) {
    std::string problem;
    if (ReadScalar(node, value, problem)) return true;
    Fail(node, path, problem);
    return false;
  }

  bool empty() const { return problems_.empty(); }

  void Throw() const {
    if (!problems_.empty()) throw ScenarioError(problems_);
  }

 private:
  std::string file_;
  std::vector<std::string> problems_;
};

}  // namespace dve::yaml
