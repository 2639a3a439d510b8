#include "sim/dataset/export_benchmark.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "sim/dataset/export_scenario.h"
#include "sim/dataset/manifest.h"
#include "sim/output/atomic_file.h"
#include "sim/scenario/world_config.h"

namespace dve::dataset {
namespace {

namespace fs = std::filesystem;

std::vector<ScenarioOverride> KeysOf(const BenchmarkSequence& sequence,
                                     const std::vector<ScenarioOverride>& extra) {
  std::vector<ScenarioOverride> keys = sequence.set;
  keys.insert(keys.end(), extra.begin(), extra.end());
  return keys;
}

Scenario LoadSequence(const BenchmarkSequence& sequence,
                      const std::vector<ScenarioOverride>& extra) {
  try {
    return LoadScenarioFile(ResolveRepositoryPath(sequence.scenario), KeysOf(sequence, extra));
  } catch (const std::exception& e) {
    throw DatasetError("sequence '" + sequence.name + "': " + e.what());
  }
}

// The positions in `set` of the sequences `only` names (all when empty).
std::vector<std::size_t> Select(const BenchmarkSetConfig& set,
                                const std::vector<std::string>& only) {
  std::string names;
  for (const BenchmarkSequence& s : set.sequences) names += (names.empty() ? "" : ", ") + s.name;
  for (const std::string& name : only) {
    const bool known = std::any_of(set.sequences.begin(), set.sequences.end(),
                                   [&](const BenchmarkSequence& s) { return s.name == name; });
    if (!known) {
      throw DatasetError("--only " + name + ": no such sequence in benchmark set '" + set.name +
                         "' (it has " + names + ")");
    }
  }
  std::vector<std::size_t> selected;
  for (std::size_t i = 0; i < set.sequences.size(); ++i) {
    if (only.empty() ||
        std::find(only.begin(), only.end(), set.sequences[i].name) != only.end()) {
      selected.push_back(i);
    }
  }
  return selected;
}

nlohmann::ordered_json MarkerOf(const BenchmarkSetConfig& set,
                                const BenchmarkExportOptions& options) {
  nlohmann::ordered_json marker;
  marker["schema"] = "dve.benchmark_set";
  marker["version"] = 1;
  marker["set"] = set.name;
  marker["format"] = FormatName(options.format);
  nlohmann::ordered_json keys = nlohmann::ordered_json::array();
  for (const ScenarioOverride& o : options.set) keys.push_back(o.key_path + "=" + o.value_yaml);
  marker["set_on_every_sequence"] = keys;
  return marker;
}

std::string ReadText(const fs::path& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// Makes `dir` this set's folder, or refuses a folder that is someone else's or another set's.
// What an interrupted call left half-written goes.
void ClaimFolder(const fs::path& dir, const BenchmarkSetConfig& set,
                 const nlohmann::ordered_json& marker) {
  const fs::path marker_path = dir / kBenchmarkMarkerFile;
  std::error_code error;
  if (fs::exists(dir) && !fs::is_directory(dir)) {
    throw DatasetError(dir.string() + ": exists and is not a folder");
  }
  if (fs::exists(dir) && !fs::is_empty(dir, error)) {
    if (!fs::exists(marker_path)) {
      throw DatasetError(dir.string() + ": not empty and not a benchmark set (no " +
                         kBenchmarkMarkerFile + "); choose a new or empty folder");
    }
    nlohmann::ordered_json existing;
    try {
      existing = nlohmann::ordered_json::parse(ReadText(marker_path));
    } catch (const std::exception& e) {
      throw DatasetError(marker_path.string() + ": unreadable: " + e.what());
    }
    if (existing != marker) {
      throw DatasetError(marker_path.string() + ": the folder holds another set, format or --set "
                         "keys (" + existing.dump() + "); choose another folder");
    }
  }
  fs::create_directories(dir);
  // The set is incomplete from here until its manifest is written again.
  fs::remove(dir / kManifestFile);
  fs::remove(dir / kBenchmarkReadmeFile);
  for (const BenchmarkSequence& s : set.sequences) fs::remove_all(dir / (s.name + ".partial"));
  WriteFileAtomically(marker_path, marker.dump(2) + "\n");
}

bool InFolder(const fs::path& dir, const BenchmarkSequence& s) {
  return fs::exists(dir / s.name / kManifestFile);
}

// Medians over a sequence's frames.csv rows.
struct FrameStats {
  double light_scale = 0.0;
  double image_mean_grey_dn = 0.0;
  double dark_pixel_share = 0.0;
  double detected[3] = {0.0, 0.0, 0.0};  // visual, depth, multimodal
};

double Median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

FrameStats StatsOf(const fs::path& frames_csv) {
  // Columns of export_scenario.cc's frames.csv: t_ns, light_scale, scene grey, image grey,
  // dark pixel share, detected visual / depth / multimodal, used ...
  std::vector<std::vector<double>> columns(8);
  std::istringstream lines(ReadText(frames_csv));
  std::string line;
  std::getline(lines, line);  // header
  while (std::getline(lines, line)) {
    std::istringstream row(line);
    std::string field;
    for (std::size_t c = 0; c < columns.size() && std::getline(row, field, ','); ++c) {
      columns[c].push_back(std::stod(field));
    }
  }
  FrameStats s;
  s.light_scale = Median(columns[1]);
  s.image_mean_grey_dn = Median(columns[3]);
  s.dark_pixel_share = Median(columns[4]);
  for (int m = 0; m < 3; ++m) s.detected[m] = Median(columns[5 + m]);
  return s;
}

std::string Keys(const std::vector<ScenarioOverride>& keys) {
  std::string text;
  for (const ScenarioOverride& o : keys) {
    text += (text.empty() ? "" : ", ") + std::string("`") + o.key_path + ": " + o.value_yaml + "`";
  }
  return text.empty() ? "no keys set" : text;
}

std::string SequenceSection(const fs::path& dir, const BenchmarkSequence& s,
                            const Scenario& scenario, const BenchmarkExportOptions& options) {
  const nlohmann::json provenance =
      nlohmann::json::parse(ReadText(dir / s.name / kProvenanceFile));
  const FrameStats stats = StatsOf(dir / s.name / kFrameMetadataFile);
  const bool flies = scenario.reference.kind != "handheld";
  char text[1024];
  std::snprintf(
      text, sizeof text,
      "- scenario: `%s` with %s%s (resolved: `%s/%s`), seed %llu\n"
      "- motion: %s; no estimator in the loop (`%s`)\n"
      "- %.2f s: %ld frames at %g Hz (%d x %d colour and registered depth), %ld IMU samples "
      "at %g Hz, ground truth at every IMU sample\n"
      "- light: scale %g (world.lighting.light_scale x sensors.camera.illuminance_scale); "
      "per frame (median) the image's mean grey is %.1f of 255 and %.0f %% of its pixels are "
      "at or below the camera's dark noise\n"
      "- features the front end detects per frame (median): %.0f visual, %.0f depth, %.0f "
      "multimodal\n",
      s.scenario.c_str(), Keys(s.set).c_str(),
      options.set.empty() ? "" : (", and " + Keys(options.set)).c_str(), s.name.c_str(),
      kScenarioFile, static_cast<unsigned long long>(scenario.seed),
      flies ? "the flight flown on ground truth (control.feedback: truth)"
            : "carried along the hand-held path",
      provenance.value("variant", std::string()).c_str(), provenance.at("end_t_s").get<double>(),
      provenance.at("frames").get<long>(), scenario.rates.camera_hz, scenario.render.width_px,
      scenario.render.height_px, provenance.at("imu_samples").get<long>(),
      scenario.rates.imu_hz, stats.light_scale, stats.image_mean_grey_dn,
      100.0 * stats.dark_pixel_share, stats.detected[0], stats.detected[1], stats.detected[2]);
  std::string section = "## " + s.name + "\n\n" + s.description + "\n\n" + text;
  if (scenario.world.generator.enabled) {
    section += "- world: procedural room (world.generator seed " +
               std::to_string(scenario.world.generator.seed) + "), its MJCF in `" + s.name +
               "/room.xml`\n";
  } else {
    section += "- world: `" + scenario.world.model + "`";
    for (const std::string& prop : scenario.world.props) section += " + `" + prop + "`";
    section += "\n";
  }
  return section + "\n";
}

std::string Readme(const fs::path& dir, const BenchmarkSetConfig& set,
                   const std::vector<Scenario>& scenarios, const BenchmarkExportOptions& options) {
  std::string present, missing;
  for (std::size_t i = 0; i < set.sequences.size(); ++i) {
    const BenchmarkSequence& s = set.sequences[i];
    if (InFolder(dir, s)) {
      present += SequenceSection(dir, s, scenarios[i], options);
    } else {
      missing += (missing.empty() ? "" : ", ") + s.name;
    }
  }
  std::string text = "# Benchmark set " + set.name + "\n\n" + set.description + "\n\n";
  text += std::string("Written by `dve export-benchmark` (dve-harness). Each sequence is a `") +
          FormatName(options.format) + "` dataset as `dve export` writes it (the harness's "
          "README, \"Datasets\"): the sensors' data, exact ground truth of the body B, "
          "`kalibr_camchain.yaml`, `kalibr_imu.yaml`, `frames.csv` (per frame: light, grey "
          "levels, dark pixels, features by modality; `used_*` are 0, as no estimator ran), "
          "`dve_scenario.yaml` and its own `manifest.sha256`. Stamps are the simulation's time "
          "plus 1 s. `sha256sum -c manifest.sha256` checks this file, `" +
          kBenchmarkMarkerFile + "` and each sequence's manifest; run it in each sequence "
          "folder to check its files. `dve replay SEQUENCE --format " +
          FormatName(options.format) + "` runs dve-harness's estimator on one.\n\n";
  if (!missing.empty()) {
    text += "Not in this folder (export them with `--only NAME`): " + missing + ".\n\n";
  }
  return text + present;
}

void WriteSetManifest(const fs::path& dir, const BenchmarkSetConfig& set) {
  std::vector<std::string> files = {kBenchmarkMarkerFile, kBenchmarkReadmeFile};
  for (const BenchmarkSequence& s : set.sequences) {
    if (InFolder(dir, s)) files.push_back(s.name + "/" + kManifestFile);
  }
  std::sort(files.begin(), files.end());
  std::string text;
  for (const std::string& file : files) text += Sha256OfFile(dir / file) + "  " + file + "\n";
  WriteFileAtomically(dir / kManifestFile, text);
}

}  // namespace

BenchmarkExportSummary ExportBenchmark(const BenchmarkSetConfig& set,
                                       const BenchmarkExportOptions& options) {
  const std::vector<std::size_t> selected = Select(set, options.only);
  // Every sequence's scenario, loaded before anything is written (the README describes those
  // exported before too).
  std::vector<Scenario> scenarios;
  for (const BenchmarkSequence& s : set.sequences) {
    scenarios.push_back(LoadSequence(s, options.set));
  }
  ClaimFolder(options.out, set, MarkerOf(set, options));

  BenchmarkExportSummary summary;
  for (const std::size_t i : selected) {
    const std::string& name = set.sequences[i].name;
    if (options.on_sequence) {
      options.on_sequence(name, summary.exported + 1, static_cast<int>(selected.size()));
    }
    ExportOptions sequence_options;
    sequence_options.format = options.format;
    sequence_options.out = options.out / name;
    sequence_options.on_progress = options.on_progress;
    const ExportSummary exported = ExportScenario(scenarios[i], sequence_options);
    summary.frames += exported.frames;
    summary.export_wall_s += exported.wall_s;
    ++summary.exported;
  }
  WriteFileAtomically(options.out / kBenchmarkReadmeFile,
                      Readme(options.out, set, scenarios, options));
  WriteSetManifest(options.out, set);
  for (const BenchmarkSequence& s : set.sequences) summary.in_folder += InFolder(options.out, s);
  return summary;
}

}  // namespace dve::dataset
