#include "sim/run/run_result.h"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace dve {
namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kSchema = "dve.run_result";

Json Number(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

double NumberOr(const Json& json, const char* key) {
  const Json& value = json.at(key);
  return value.is_null() ? std::numeric_limits<double>::quiet_NaN() : value.get<double>();
}

}  // namespace

std::string RunResultToJson(const RunResult& r) {
  Json json;
  json["schema"] = kSchema;
  json["version"] = kRunResultVersion;
  json["scenario"] = r.scenario;
  json["seed"] = r.seed;
  json["variant"] = r.variant;
  json["overrides"] = r.overrides;
  json["outcome"] = OutcomeName(r.outcome);
  json["end_t_s"] = r.end_t_s;
  json["reason"] = r.reason;
  json["duration_s"] = r.duration_s;
  const RunMetrics& m = r.metrics;
  json["metrics"] = {{"ate_rmse_m", Number(m.ate_rmse_m)},
                     {"ate_unaligned_rmse_m", Number(m.ate_unaligned_rmse_m)},
                     {"final_drift_percent", Number(m.final_drift_percent)},
                     {"tracking_rms_m", Number(m.tracking_rms_m)},
                     {"max_position_error_m", Number(m.max_position_error_m)},
                     {"distance_travelled_m", Number(m.distance_travelled_m)},
                     {"track_audit_off_share", Number(m.track_audit_off_share)},
                     {"map_accuracy_p90_m", Number(m.map_accuracy_p90_m)},
                     {"map_completeness_p90_m", Number(m.map_completeness_p90_m)}};
  Json criteria = Json::array();
  for (const CriterionResult& c : r.criteria) {
    criteria.push_back(
        {{"name", c.name}, {"measured", c.measured}, {"limit", c.limit}, {"passed", c.passed}});
  }
  json["criteria"] = criteria;
  return json.dump(2) + "\n";
}

RunResult RunResultFromJson(const std::string& text, const std::string& label) {
  try {
    const Json json = Json::parse(text);
    if (json.at("schema") != kSchema || json.at("version") != kRunResultVersion) {
      throw std::invalid_argument("not a " + std::string(kSchema) + " version " +
                                  std::to_string(kRunResultVersion) + " file");
    }
    RunResult r;
    r.scenario = json.at("scenario").get<std::string>();
    r.seed = json.at("seed").get<std::uint64_t>();
    r.variant = json.at("variant").get<std::string>();
    r.overrides = json.at("overrides").get<std::vector<std::string>>();
    r.outcome = OutcomeFromName(json.at("outcome").get<std::string>());
    r.end_t_s = json.at("end_t_s").get<double>();
    r.reason = json.at("reason").get<std::string>();
    r.duration_s = json.at("duration_s").get<double>();
    const Json& m = json.at("metrics");
    r.metrics.ate_rmse_m = NumberOr(m, "ate_rmse_m");
    r.metrics.ate_unaligned_rmse_m = NumberOr(m, "ate_unaligned_rmse_m");
    r.metrics.final_drift_percent = NumberOr(m, "final_drift_percent");
    r.metrics.tracking_rms_m = NumberOr(m, "tracking_rms_m");
    r.metrics.max_position_error_m = NumberOr(m, "max_position_error_m");
    r.metrics.distance_travelled_m = NumberOr(m, "distance_travelled_m");
    r.metrics.track_audit_off_share = NumberOr(m, "track_audit_off_share");
    r.metrics.map_accuracy_p90_m = NumberOr(m, "map_accuracy_p90_m");
    r.metrics.map_completeness_p90_m = NumberOr(m, "map_completeness_p90_m");
    for (const Json& c : json.at("criteria")) {
      r.criteria.push_back({c.at("name").get<std::string>(), c.at("measured").get<std::string>(),
                            c.at("limit").get<std::string>(), c.at("passed").get<bool>()});
    }
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(label + ": not a readable run result: " + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(label + ": " + e.what());
  }
}

}  // namespace dve
