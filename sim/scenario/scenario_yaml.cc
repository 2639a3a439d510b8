#include "sim/scenario/scenario_yaml.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/scenario/assumed_sensors.h"
#include "sim/scenario/yaml_archive.h"

namespace dve {
namespace {

std::string JoinLines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += (text.empty() ? "" : "\n") + line;
  return text;
}

struct ParsedScenario {
  Scenario scenario;
  std::map<std::string, int> key_lines;
};

std::string Describe(const ScenarioOverride& o) { return o.key_path + "=" + o.value_yaml; }

std::vector<std::string> SplitPath(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t dot = path.find('.', begin);
    parts.push_back(path.substr(begin, dot - begin));
    if (dot == std::string::npos) return parts;
    begin = dot + 1;
  }
}

// Sets `o` in the document `root`, after checking its path against `keys`, every key a scenario
// has (the resolved defaults), so a misspelt override is named as such.
void ApplyOverride(YAML::Node root, const ScenarioOverride& o, const YAML::Node& keys,
                   const std::string& file_label) {
  const auto fail = [&](const std::string& problem) {
    throw ScenarioError({file_label + ": override " + Describe(o) + ": " + problem});
  };
  YAML::Node value;
  try {
    value = YAML::Load(o.value_yaml);
  } catch (const YAML::ParserException& e) {
    fail("malformed YAML value: " + e.msg);
  }
  YAML::Node known = keys;
  const std::vector<std::string> parts = SplitPath(o.key_path);
  std::string walked;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    if (!known.IsMap()) fail("'" + walked + "' has no keys below it");
    std::vector<std::string> keys;
    for (const auto& entry : known) keys.push_back(entry.first.as<std::string>());
    if (!known[part]) {
      const std::string near = yaml::ClosestKey(part, keys);
      fail("unknown key '" + part + "'" + (walked.empty() ? "" : " in '" + walked + "'") +
           (near.empty() ? "" : " (did you mean '" + near + "'?)"));
    }
    known.reset(known[part]);
    walked = yaml::JoinPath(walked, part);
  }
  YAML::Node node = root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (!node[parts[i]] || !node[parts[i]].IsMap()) node[parts[i]] = YAML::Node(YAML::NodeType::Map);
    node.reset(node[parts[i]]);
  }
  node[parts.back()] = value;
}

ParsedScenario Parse(const std::string& text, const std::string& file_label,
                     const std::vector<ScenarioOverride>& overrides = {}) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError({file_label + ":" + std::to_string(e.mark.line + 1) +
                         ": malformed YAML: " + e.msg});
  }
  if (!root.IsMap()) {
    throw ScenarioError({file_label + ":1: the scenario must be a YAML mapping of keys, got " +
                         yaml::KindOf(root)});
  }
  if (!overrides.empty()) {
    const YAML::Node keys = YAML::Load(ScenarioToYaml(Scenario{}));
    for (const ScenarioOverride& o : overrides) ApplyOverride(root, o, keys, file_label);
  }
  yaml::ReadContext context{file_label, {}, {}};
  ParsedScenario parsed;
  yaml::ReadArchive::ReadStruct(root, "", context, parsed.scenario);
  if (!context.errors.empty()) {
    std::stable_sort(context.errors.begin(), context.errors.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<std::string> problems;
    for (auto& [line, message] : context.errors) problems.push_back(std::move(message));
    throw ScenarioError(std::move(problems));
  }
  parsed.key_lines = std::move(context.key_lines);
  FillAssumedSensorModel(parsed.scenario, [&parsed](const std::string& key) {
    return parsed.key_lines.count(key) > 0;
  });
  return parsed;
}

// The line of `path`, or of its nearest ancestor given in the file (a default value that fails a
// cross-field check has no line of its own); 0 when nothing on the path was given.
int LineOfPath(const std::map<std::string, int>& key_lines, std::string path) {
  while (true) {
    const auto it = key_lines.find(path);
    if (it != key_lines.end()) return it->second;
    const std::size_t dot = path.find_last_of('.');
    if (dot == std::string::npos) return 0;
    path.resize(dot);
  }
}

}  // namespace

ScenarioError::ScenarioError(std::vector<std::string> problems)
    : std::runtime_error(JoinLines(problems)), problems_(std::move(problems)) {}

Scenario ParseScenarioYaml(const std::string& text, const std::string& file_label) {
  return Parse(text, file_label).scenario;
}

ScenarioOverride ParseScenarioOverride(const std::string& assignment) {
  const std::size_t equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == assignment.size()) {
    throw ScenarioError({"override '" + assignment + "': expected key.path=value"});
  }
  return {assignment.substr(0, equals), assignment.substr(equals + 1)};
}

Scenario LoadScenarioYaml(const std::string& text, const std::string& file_label,
                          const std::vector<ScenarioOverride>& overrides) {
  ParsedScenario parsed = Parse(text, file_label, overrides);
  try {
    parsed.scenario.Validate();
  } catch (const ConfigError& e) {
    for (const ScenarioOverride& o : overrides) {
      if (e.key_path() == o.key_path || e.key_path().rfind(o.key_path + ".", 0) == 0) {
        throw ScenarioError({file_label + ": override " + Describe(o) + ": " + e.key_path() +
                             ": " + e.problem()});
      }
    }
    const int line = LineOfPath(parsed.key_lines, e.key_path());
    const std::string where = line > 0 ? ":" + std::to_string(line) : "";
    throw ScenarioError({file_label + where + ": " + e.key_path() + ": " + e.problem()});
  }
  return parsed.scenario;
}

Scenario LoadScenarioFile(const std::string& path,
                          const std::vector<ScenarioOverride>& overrides) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw ScenarioError({path + ": cannot open the scenario file (not a readable file)"});
  }
  std::ifstream file(path);
  if (!file) throw ScenarioError({path + ": cannot open the scenario file"});
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) throw ScenarioError({path + ": read error"});
  return LoadScenarioYaml(text.str(), path, overrides);
}

std::string ScenarioToYaml(const Scenario& scenario) {
  YAML::Emitter out;
  yaml::WriteArchive::WriteStruct(out, scenario);
  return std::string(out.c_str()) + "\n";
}

}  // namespace dve
