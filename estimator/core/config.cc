#include "estimator/core/config.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>

namespace dve {

ConfigError::ConfigError(std::string key_path, std::string problem)
    : std::invalid_argument(key_path + ": " + problem),
      key_path_(std::move(key_path)),
      problem_(std::move(problem)) {}

std::string FormatValue(double value) {
  // The shortest %g form that reads back to the same double.
  char buffer[32];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value || std::isnan(value)) break;
  }
  return buffer;
}

void RequireFinite(const std::string& key, double value) {
  if (!std::isfinite(value)) throw ConfigError(key, "must be finite, got " + FormatValue(value));
}

void RequireAtLeast(const std::string& key, double value, double minimum) {
  RequireFinite(key, value);
  if (value < minimum) {
    throw ConfigError(key, "must be >= " + FormatValue(minimum) + ", got " + FormatValue(value));
  }
}

void RequirePositive(const std::string& key, double value) {
  RequireFinite(key, value);
  if (value <= 0.0) throw ConfigError(key, "must be > 0, got " + FormatValue(value));
}

void RequireInRange(const std::string& key, double value, double minimum, double maximum) {
  RequireFinite(key, value);
  if (value < minimum || value > maximum) {
    throw ConfigError(key, "must be in [" + FormatValue(minimum) + ", " + FormatValue(maximum) +
                               "], got " + FormatValue(value));
  }
}

void RequireOneOf(const std::string& key, const std::string& value,
                  std::initializer_list<const char*> allowed) {
  std::string list;
  for (const char* option : allowed) {
    if (value == option) return;
    list += list.empty() ? "" : ", ";
    list += option;
  }
  throw ConfigError(key, "must be one of {" + list + "}, got '" + value + "'");
}

}  // namespace dve
