#include "sim/study/study_plan.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sim/scenario/world_config.h"

namespace dve {
namespace {

std::string ReadBytes(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error("cannot read '" + path + "'");
  std::ostringstream bytes;
  bytes << file.rdbuf();
  return bytes.str();
}

}  // namespace

std::string ShortKey(const std::string& key_path) {
  const std::size_t dot = key_path.find_last_of('.');
  return dot == std::string::npos ? key_path : key_path.substr(dot + 1);
}

std::uint64_t Fnv1a64(const std::string& bytes) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const unsigned char byte : bytes) {
    hash ^= byte;
    hash *= 1099511628211ull;
  }
  return hash;
}

std::uint64_t HashFile(const std::string& path) { return Fnv1a64(ReadBytes(path)); }

std::string Hex(std::uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

StudyPlan PlanStudy(const std::string& study_file) {
  StudyPlan plan;
  plan.config = LoadStudyFile(study_file);
  plan.study_file = study_file;
  plan.study_hash = HashFile(study_file);
  const StudyConfig& study = plan.config;

  // The grid, first axis outermost: a mixed-radix counter over the axes' value indices.
  std::size_t combinations = 1;
  for (const SweepAxis& axis : study.sweep) combinations *= axis.values_yaml.size();
  for (const std::string& scenario_file : study.scenarios) {
    const std::string scenario_name =
        LoadScenarioFile(ResolveRepositoryPath(scenario_file), study.set).name;
    for (std::size_t combination = 0; combination < combinations; ++combination) {
      StudyCell cell;
      cell.index = static_cast<int>(plan.cells.size());
      char id[32];
      std::snprintf(id, sizeof id, "cell_%03d", cell.index);
      cell.id = id;
      cell.scenario_file = scenario_file;
      cell.scenario_name = scenario_name;
      cell.overrides = study.set;
      cell.label = scenario_name;
      std::size_t rest = combination;
      std::vector<std::size_t> digits(study.sweep.size());
      for (std::size_t a = study.sweep.size(); a-- > 0;) {
        digits[a] = rest % study.sweep[a].values_yaml.size();
        rest /= study.sweep[a].values_yaml.size();
      }
      for (std::size_t a = 0; a < study.sweep.size(); ++a) {
        const SweepAxis& axis = study.sweep[a];
        const std::string& value = axis.values_yaml[digits[a]];
        cell.sweep_values.emplace_back(axis.key_path, value);
        cell.overrides.push_back({axis.key_path, value});
        cell.label += " " + ShortKey(axis.key_path) + "=" + value;
      }
      for (const std::uint64_t seed : study.seeds) {
        PlannedRun run;
        run.index = static_cast<int>(plan.runs.size());
        run.cell = cell.index;
        run.seed = seed;
        char dir[96];
        std::snprintf(dir, sizeof dir, "runs/%s/seed_%04llu", cell.id.c_str(),
                      static_cast<unsigned long long>(seed));
        run.dir = dir;
        plan.runs.push_back(run);
      }
      plan.cells.push_back(std::move(cell));
    }
  }
  return plan;
}

std::vector<PlannedRun> ShardOf(const StudyPlan& plan, int index, int count) {
  if (count < 1 || index < 1 || index > count) {
    throw std::invalid_argument("shard " + std::to_string(index) + "/" + std::to_string(count) +
                                ": expected I/N with 1 <= I <= N");
  }
  std::vector<PlannedRun> runs;
  for (const PlannedRun& run : plan.runs) {
    if (run.index % count == index - 1) runs.push_back(run);
  }
  return runs;
}

}  // namespace dve
