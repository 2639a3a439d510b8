#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "sim/scenario/study_config.h"
#include "sim/scenario/world_config.h"
#include "sim/scenario/yaml_archive.h"
#include "sim/scenario/yaml_problem_list.h"

namespace dve {
namespace {

// Reads one study document, collecting every problem before throwing.
class StudyReader : yaml::ProblemList {
 public:
  using ProblemList::ProblemList;

  StudyConfig Read(const YAML::Node& root) {
    StudyConfig study;
    if (!root.IsMap()) {
      Fail(root, "", std::string("a study must be a YAML mapping of keys, got ") +
                         yaml::KindOf(root));
      Throw();
    }
    static const std::vector<std::string> kKeys = {"name",  "description", "scenarios",
                                                   "seeds", "set",         "sweep",
                                                   "criteria", "run_timeout_s"};
    std::set<std::string> seen;
    for (const auto& entry : root) {
      std::string key;
      if (!Key(entry.first, "", key)) continue;
      if (!seen.insert(key).second) {
        Fail(entry.first, key, "duplicate key");
        continue;
      }
      const YAML::Node& value = entry.second;
      if (key == "name") {
        Scalar(value, key, study.name);
      } else if (key == "description") {
        Scalar(value, key, study.description);
      } else if (key == "scenarios") {
        study.scenarios = StringList(value, key);
      } else if (key == "seeds") {
        study.seeds = Seeds(value);
      } else if (key == "set") {
        for (const SweepAxis& axis : KeyValues(value, key, false)) {
          study.set.push_back({axis.key_path, axis.values_yaml.front()});
        }
      } else if (key == "sweep") {
        study.sweep = KeyValues(value, key, true);
      } else if (key == "criteria") {
        Criteria(value, study);
      } else if (key == "run_timeout_s") {
        Scalar(value, key, study.run_timeout_s);
        if (!(study.run_timeout_s > 0.0)) Fail(value, key, "must be > 0");
      } else {
        Unknown(entry.first, "", key, kKeys);
      }
    }
    Require(root, seen, "name");
    Require(root, seen, "scenarios");
    Require(root, seen, "seeds");
    if (seen.count("name") && !ValidName(study.name)) {
      Fail(root["name"], "name", "may hold only a-z, 0-9 and '_', got '" + study.name + "'");
    }
    if (seen.count("scenarios") && study.scenarios.empty()) {
      Fail(root["scenarios"], "scenarios", "must name at least one scenario file");
    }
    if (seen.count("seeds") && study.seeds.empty()) {
      Fail(root["seeds"], "seeds", "must hold at least one seed");
    }
    Throw();
    return study;
  }

  /// Every cell's scenario loads with its overrides (the sweep axes one value at a time, each
  /// with the study's `set`).
  void CheckCells(const StudyConfig& study, const YAML::Node& root) {
    for (std::size_t s = 0; s < study.scenarios.size(); ++s) {
      const std::string scenario = ResolveRepositoryPath(study.scenarios[s]);
      const YAML::Node where = root["scenarios"][s];
      try {
        LoadScenarioFile(scenario, study.set);
      } catch (const std::exception& e) {
        Fail(where, "scenarios[" + std::to_string(s) + "]", e.what());
        continue;
      }
      for (const SweepAxis& axis : study.sweep) {
        for (std::size_t v = 0; v < axis.values_yaml.size(); ++v) {
          std::vector<ScenarioOverride> overrides = study.set;
          overrides.push_back({axis.key_path, axis.values_yaml[v]});
          try {
            LoadScenarioFile(scenario, overrides);
          } catch (const std::exception& e) {
            Fail(root["sweep"][axis.key_path][v], "sweep." + axis.key_path, e.what());
          }
        }
      }
    }
    Throw();
  }

 private:
  static bool ValidName(const std::string& name) {
    if (name.empty()) return false;
    for (char c : name) {
      if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
    }
    return true;
  }

  void Require(const YAML::Node& root, const std::set<std::string>& seen, const char* key) {
    if (!seen.count(key)) Fail(root, key, "missing (a study must give it)");
  }

  std::vector<std::string> StringList(const YAML::Node& node, const std::string& path) {
    std::vector<std::string> items;
    if (!node.IsSequence()) {
      Fail(node, path, std::string("expected a list, got ") + yaml::KindOf(node));
      return items;
    }
    for (std::size_t i = 0; i < node.size(); ++i) {
      std::string item;
      if (Scalar(node[i], path + "[" + std::to_string(i) + "]", item)) items.push_back(item);
    }
    return items;
  }

  // A list of seeds, or {from: A, to: B} (both included).
  std::vector<std::uint64_t> Seeds(const YAML::Node& node) {
    std::vector<std::uint64_t> seeds;
    if (node.IsSequence()) {
      std::set<std::uint64_t> unique;
      for (std::size_t i = 0; i < node.size(); ++i) {
        std::uint64_t seed = 0;
        const std::string path = "seeds[" + std::to_string(i) + "]";
        if (!Scalar(node[i], path, seed)) continue;
        if (!unique.insert(seed).second) Fail(node[i], path, "seed listed twice");
        seeds.push_back(seed);
      }
      return seeds;
    }
    if (!node.IsMap()) {
      Fail(node, "seeds", std::string("expected a list or {from, to}, got ") +
                              yaml::KindOf(node));
      return seeds;
    }
    std::uint64_t from = 0, to = 0;
    bool have_from = false, have_to = false;
    for (const auto& entry : node) {
      std::string key;
      if (!Key(entry.first, "seeds", key)) continue;
      if (key == "from") {
        have_from = Scalar(entry.second, "seeds.from", from);
      } else if (key == "to") {
        have_to = Scalar(entry.second, "seeds.to", to);
      } else {
        Unknown(entry.first, "seeds", key, {"from", "to"});
      }
    }
    if (!have_from || !have_to) {
      Fail(node, "seeds", "a range needs both 'from' and 'to'");
    } else if (to < from) {
      Fail(node, "seeds.to", "must be >= seeds.from (" + std::to_string(from) + ")");
    } else if (to - from >= 100000) {
      Fail(node, "seeds", "more than 100000 seeds");
    } else {
      for (std::uint64_t s = from; s <= to; ++s) seeds.push_back(s);
    }
    return seeds;
  }

  // A mapping of dotted scenario keys to values: lists of values for a sweep, one value each
  // for `set`.
  std::vector<SweepAxis> KeyValues(const YAML::Node& node, const std::string& path,
                                   bool lists) {
    std::vector<SweepAxis> axes;
    if (!node.IsMap()) {
      Fail(node, path, std::string("expected a mapping of scenario keys, got ") +
                           yaml::KindOf(node));
      return axes;
    }
    std::set<std::string> seen;
    for (const auto& entry : node) {
      std::string key;
      if (!Key(entry.first, path, key)) continue;
      const std::string key_path = path + "." + key;
      if (!seen.insert(key).second) {
        Fail(entry.first, key_path, "duplicate key");
        continue;
      }
      SweepAxis axis{key, {}};
      if (!lists) {
        axis.values_yaml.push_back(Emit(entry.second));
      } else if (!entry.second.IsSequence() || entry.second.size() == 0) {
        Fail(entry.second, key_path, std::string("expected a non-empty list of values, got ") +
                                         yaml::KindOf(entry.second));
        continue;
      } else {
        for (const YAML::Node& value : entry.second) axis.values_yaml.push_back(Emit(value));
      }
      axes.push_back(std::move(axis));
    }
    return axes;
  }

  void Criteria(const YAML::Node& node, StudyConfig& study) {
    if (!node.IsMap()) {
      Fail(node, "criteria", std::string("expected a mapping, got ") + yaml::KindOf(node));
      return;
    }
    for (const auto& entry : node) {
      std::string key;
      if (!Key(entry.first, "criteria", key)) continue;
      if (key == "success_rate_min") {
        if (Scalar(entry.second, "criteria.success_rate_min", study.success_rate_min) &&
            !(study.success_rate_min >= 0.0 && study.success_rate_min <= 1.0)) {
          Fail(entry.second, "criteria.success_rate_min", "must be in [0, 1]");
        }
      } else {
        Unknown(entry.first, "criteria", key, {"success_rate_min"});
      }
    }
  }

  static std::string Emit(const YAML::Node& value) {
    YAML::Emitter out;
    out << YAML::Flow << value;
    return out.c_str();
  }
};

}  // namespace

StudyConfig LoadStudyFile(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw ScenarioError({path + ": cannot open the study file (not a readable file)"});
  }
  std::ifstream file(path);
  if (!file) throw ScenarioError({path + ": cannot open the study file"});
  std::ostringstream text;
  text << file.rdbuf();
  return LoadStudyYaml(text.str(), path);
}

StudyConfig LoadStudyYaml(const std::string& text, const std::string& file_label) {
  const std::string& path = file_label;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError({path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " +
                         e.msg});
  }
  StudyReader reader(path);
  StudyConfig study = reader.Read(root);
  reader.CheckCells(study, root);
  return study;
}

}  // namespace dve
