#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "sim/scenario/benchmark_config.h"
#include "sim/scenario/world_config.h"
#include "sim/scenario/yaml_archive.h"
#include "sim/scenario/yaml_problem_list.h"

namespace dve {
namespace {

bool IsIdentifier(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  }
  return true;
}

std::string FlowYaml(const YAML::Node& value) {
  YAML::Emitter out;
  out << YAML::Flow << value;
  return out.c_str();
}

// Reads one benchmark set document, collecting every problem before throwing.
class BenchmarkSetReader : yaml::ProblemList {
 public:
  using ProblemList::ProblemList;

  BenchmarkSetConfig Read(const YAML::Node& root) {
    BenchmarkSetConfig set;
    if (!root.IsMap()) {
      Fail(root, "", std::string("a benchmark set must be a YAML mapping, got ") +
                         yaml::KindOf(root));
      Throw();
    }
    std::set<std::string> seen;
    for (const auto& entry : root) {
      std::string key;
      if (!Key(entry.first, "", key)) continue;
      if (!seen.insert(key).second) {
        Fail(entry.first, key, "duplicate key");
      } else if (key == "name") {
        Scalar(entry.second, key, set.name);
      } else if (key == "description") {
        Scalar(entry.second, key, set.description);
      } else if (key == "sequences") {
        Sequences(entry.second, set);
      } else {
        Unknown(entry.first, "", key, {"name", "description", "sequences"});
      }
    }
    Require(root, seen, "name", "");
    Require(root, seen, "sequences", "");
    if (seen.count("name") && !IsIdentifier(set.name)) {
      Fail(root["name"], "name", "may hold only a-z, 0-9 and '_', got '" + set.name + "'");
    }
    if (seen.count("sequences") && set.sequences.empty() && empty()) {
      Fail(root["sequences"], "sequences", "must list at least one sequence");
    }
    Throw();
    return set;
  }

  /// Every sequence's scenario loads with its keys.
  void CheckScenarios(const BenchmarkSetConfig& set, const YAML::Node& root) {
    for (std::size_t i = 0; i < set.sequences.size(); ++i) {
      const BenchmarkSequence& s = set.sequences[i];
      try {
        LoadScenarioFile(ResolveRepositoryPath(s.scenario), s.set);
      } catch (const std::exception& e) {
        Fail(root["sequences"][i], "sequences[" + std::to_string(i) + "] (" + s.name + ")",
             e.what());
      }
    }
    Throw();
  }

 private:
  void Sequences(const YAML::Node& node, BenchmarkSetConfig& set) {
    if (!node.IsSequence()) {
      Fail(node, "sequences", std::string("expected a list, got ") + yaml::KindOf(node));
      return;
    }
    std::set<std::string> names;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string path = "sequences[" + std::to_string(i) + "]";
      BenchmarkSequence sequence = Sequence(node[i], path);
      if (!sequence.name.empty() && !names.insert(sequence.name).second) {
        Fail(node[i]["name"], path + ".name", "'" + sequence.name + "' is listed twice");
      }
      set.sequences.push_back(std::move(sequence));
    }
  }

  BenchmarkSequence Sequence(const YAML::Node& node, const std::string& path) {
    BenchmarkSequence sequence;
    if (!node.IsMap()) {
      Fail(node, path, std::string("expected a mapping, got ") + yaml::KindOf(node));
      return sequence;
    }
    std::set<std::string> seen;
    for (const auto& entry : node) {
      std::string key;
      if (!Key(entry.first, path, key)) continue;
      const std::string key_path = path + "." + key;
      if (!seen.insert(key).second) {
        Fail(entry.first, key_path, "duplicate key");
      } else if (key == "name") {
        if (Scalar(entry.second, key_path, sequence.name) && !IsIdentifier(sequence.name)) {
          Fail(entry.second, key_path,
               "may hold only a-z, 0-9 and '_', got '" + sequence.name + "'");
        }
      } else if (key == "scenario") {
        Scalar(entry.second, key_path, sequence.scenario);
      } else if (key == "description") {
        Scalar(entry.second, key_path, sequence.description);
      } else if (key == "set") {
        sequence.set = Overrides(entry.second, key_path);
      } else {
        Unknown(entry.first, path, key, {"name", "scenario", "description", "set"});
      }
    }
    Require(node, seen, "name", path);
    Require(node, seen, "scenario", path);
    return sequence;
  }

  // A mapping of dotted scenario keys to one value each.
  std::vector<ScenarioOverride> Overrides(const YAML::Node& node, const std::string& path) {
    std::vector<ScenarioOverride> overrides;
    if (!node.IsMap()) {
      Fail(node, path, std::string("expected a mapping of scenario keys, got ") +
                           yaml::KindOf(node));
      return overrides;
    }
    std::set<std::string> seen;
    for (const auto& entry : node) {
      std::string key;
      if (!Key(entry.first, path, key)) continue;
      if (!seen.insert(key).second) {
        Fail(entry.first, path + "." + key, "duplicate key");
      } else {
        overrides.push_back({key, FlowYaml(entry.second)});
      }
    }
    return overrides;
  }

  void Require(const YAML::Node& node, const std::set<std::string>& seen, const char* key,
               const std::string& parent) {
    if (!seen.count(key)) Fail(node, yaml::JoinPath(parent, key), "missing");
  }
};

}  // namespace

BenchmarkSetConfig LoadBenchmarkSetFile(const std::string& path) {
  std::error_code error;
  std::ifstream file(path);
  if (!std::filesystem::is_regular_file(path, error) || !file) {
    throw ScenarioError({path + ": cannot open the benchmark set file (not a readable file)"});
  }
  std::ostringstream text;
  text << file.rdbuf();
  return LoadBenchmarkSetYaml(text.str(), path);
}

BenchmarkSetConfig LoadBenchmarkSetYaml(const std::string& text, const std::string& file_label) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError({file_label + ":" + std::to_string(e.mark.line + 1) +
                         ": malformed YAML: " + e.msg});
  }
  BenchmarkSetReader reader(file_label);
  BenchmarkSetConfig set = reader.Read(root);
  reader.CheckScenarios(set, root);
  return set;
}

}  // namespace dve
