#pragma once

#include <initializer_list>
#include <stdexcept>
#include <string>

/// Conventions shared by every configuration struct of the project.
///
/// A config struct is a plain struct with defaults and two members:
///   template <class Archive> void Serialize(Archive& a) { a.Field("key", key); ... }
///   void Validate() const;   // throws ConfigError naming the key and the value
/// Serialize lists the fields by their YAML key; the YAML archives of sim/scenario read and
/// write through it, so no estimator struct depends on yaml-cpp. Field types: bool, int,
/// std::int64_t, std::uint64_t, double, std::string, Eigen::Vector3d, std::vector of those or of
/// config structs, and nested config structs.
namespace dve {

/// A configuration value that is out of range or inconsistent. `key_path` is dotted and
/// relative to the struct that threw; enclosing structs prefix their own key on the way out
/// (ValidateNested), so the loader can report the full path and its line in the file.
class ConfigError : public std::invalid_argument {
 public:
  ConfigError(std::string key_path, std::string problem);
  const std::string& key_path() const { return key_path_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string key_path_;
  std::string problem_;
};

/// Formats a number the way the messages quote values (shortest round-trip form).
std::string FormatValue(double value);

void RequireFinite(const std::string& key, double value);
void RequireAtLeast(const std::string& key, double value, double minimum);
void RequirePositive(const std::string& key, double value);
void RequireInRange(const std::string& key, double value, double minimum, double maximum);
void RequireOneOf(const std::string& key, const std::string& value,
                  std::initializer_list<const char*> allowed);

/// Validates a nested struct and prefixes `key` to the path of any ConfigError it throws.
template <class Config>
void ValidateNested(const std::string& key, const Config& config) {
  try {
    config.Validate();
  } catch (const ConfigError& e) {
    throw ConfigError(key + "." + e.key_path(), e.problem());
  }
}

}  // namespace dve
