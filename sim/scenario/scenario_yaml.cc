#include "sim/scenario/scenario_yaml.h"

#include <algorithm>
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

ParsedScenario Parse(const std::string& text, const std::string& file_label) {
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

Scenario LoadScenarioYaml(const std::string& text, const std::string& file_label) {
  ParsedScenario parsed = Parse(text, file_label);
  try {
    parsed.scenario.Validate();
  } catch (const ConfigError& e) {
    const int line = LineOfPath(parsed.key_lines, e.key_path());
    const std::string where = line > 0 ? ":" + std::to_string(line) : "";
    throw ScenarioError({file_label + where + ": " + e.key_path() + ": " + e.problem()});
  }
  return parsed.scenario;
}

Scenario LoadScenarioFile(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw ScenarioError({path + ": cannot open the scenario file"});
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) throw ScenarioError({path + ": read error"});
  return LoadScenarioYaml(text.str(), path);
}

std::string ScenarioToYaml(const Scenario& scenario) {
  YAML::Emitter out;
  yaml::WriteArchive::WriteStruct(out, scenario);
  return std::string(out.c_str()) + "\n";
}

}  // namespace dve
