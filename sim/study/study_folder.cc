#include "sim/study/study_folder.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sim/output/atomic_file.h"

namespace dve {
namespace {

using Json = nlohmann::ordered_json;
constexpr const char* kSchema = "dve.study";
constexpr int kVersion = 1;

Json ToJson(const StudyManifest& m) {
  Json json;
  json["schema"] = kSchema;
  json["version"] = kVersion;
  json["name"] = m.name;
  json["study_file"] = m.study_file;
  json["study_hash"] = m.study_hash;
  json["build_id"] = m.build_id;
  json["success_rate_min"] = m.success_rate_min;
  Json cells = Json::array();
  for (const StudyCell& c : m.cells) {
    Json sweep = Json::array();
    for (const auto& [key, value] : c.sweep_values) sweep.push_back({key, value});
    cells.push_back({{"id", c.id}, {"scenario_file", c.scenario_file},
                     {"scenario_name", c.scenario_name}, {"label", c.label},
                     {"sweep", sweep}});
  }
  json["cells"] = cells;
  Json runs = Json::array();
  for (const PlannedRun& r : m.runs) runs.push_back({r.cell, r.seed, r.dir});
  json["runs"] = runs;
  return json;
}

StudyManifest FromJson(const Json& json) {
  if (json.at("schema") != kSchema || json.at("version") != kVersion) {
    throw std::invalid_argument("not a dve.study version 1 manifest");
  }
  StudyManifest m;
  m.name = json.at("name").get<std::string>();
  m.study_file = json.at("study_file").get<std::string>();
  m.study_hash = json.at("study_hash").get<std::string>();
  m.build_id = json.at("build_id").get<std::string>();
  m.success_rate_min = json.at("success_rate_min").get<double>();
  for (const Json& c : json.at("cells")) {
    StudyCell cell;
    cell.index = static_cast<int>(m.cells.size());
    cell.id = c.at("id").get<std::string>();
    cell.scenario_file = c.at("scenario_file").get<std::string>();
    cell.scenario_name = c.at("scenario_name").get<std::string>();
    cell.label = c.at("label").get<std::string>();
    for (const Json& kv : c.at("sweep")) {
      cell.sweep_values.emplace_back(kv.at(0).get<std::string>(), kv.at(1).get<std::string>());
    }
    m.cells.push_back(std::move(cell));
  }
  for (const Json& r : json.at("runs")) {
    PlannedRun run;
    run.index = static_cast<int>(m.runs.size());
    run.cell = r.at(0).get<int>();
    run.seed = r.at(1).get<std::uint64_t>();
    run.dir = r.at(2).get<std::string>();
    if (run.cell < 0 || run.cell >= static_cast<int>(m.cells.size())) {
      throw std::invalid_argument("run " + run.dir + " names no cell");
    }
    m.runs.push_back(std::move(run));
  }
  return m;
}

std::string ReadText(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return "";
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

}  // namespace

StudyManifest ManifestOf(const StudyPlan& plan, const std::string& build_id) {
  StudyManifest m;
  m.name = plan.config.name;
  m.study_file = plan.study_file;
  m.study_hash = Hex(plan.study_hash);
  m.build_id = build_id;
  m.success_rate_min = plan.config.success_rate_min;
  m.cells = plan.cells;
  for (StudyCell& cell : m.cells) cell.overrides.clear();
  m.runs = plan.runs;
  return m;
}

void PrepareStudyFolder(const StudyManifest& manifest, const std::string& out_dir) {
  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error) {
    throw StudyFolderError("cannot create study folder '" + out_dir + "': " + error.message());
  }
  const std::string path = out_dir + "/study.json";
  if (!std::filesystem::exists(path)) {
    if (!std::filesystem::is_empty(out_dir)) {
      throw StudyFolderError("'" + out_dir + "' is not empty and holds no study.json: it is not "
                             "a study folder; give a new --out");
    }
    WriteFileAtomically(path, ToJson(manifest).dump(2) + "\n");
    return;
  }
  const StudyManifest existing = ReadStudyManifest(out_dir);
  if (existing.study_hash != manifest.study_hash) {
    throw StudyFolderError("'" + out_dir + "' holds results of another version of the study (" +
                           existing.study_file + ", hash " + existing.study_hash + "; this file " +
                           manifest.study_hash + "): results are never mixed; give a new --out");
  }
  if (existing.build_id != manifest.build_id) {
    throw StudyFolderError("'" + out_dir + "' holds results of another build of dve (" +
                           existing.build_id + "; this one " + manifest.build_id +
                           "): results are never mixed; give a new --out");
  }
}

StudyManifest ReadStudyManifest(const std::string& out_dir) {
  const std::string path = out_dir + "/study.json";
  const std::string text = ReadText(path);
  if (text.empty()) throw StudyFolderError(path + ": missing or empty: not a study folder");
  try {
    return FromJson(Json::parse(text));
  } catch (const std::exception& e) {
    throw StudyFolderError(path + ": unreadable study manifest: " + e.what());
  }
}

std::optional<RunResult> FinishedResult(const std::string& out_dir, const StudyManifest& manifest,
                                        const PlannedRun& run) {
  const std::string path = out_dir + "/" + run.dir + "/result.json";
  const std::string text = ReadText(path);
  if (text.empty()) return std::nullopt;
  try {
    RunResult result = RunResultFromJson(text, path);
    if (result.seed != run.seed || result.scenario != manifest.cells[run.cell].scenario_name) {
      return std::nullopt;
    }
    return result;
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

std::string CurrentBuildId() { return Hex(HashFile("/proc/self/exe")); }

}  // namespace dve
