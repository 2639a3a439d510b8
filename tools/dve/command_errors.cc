#include <iostream>

#include "estimator/core/config.h"
#include "sim/scenario/scenario_yaml.h"
#include "tools/dve/commands.h"

namespace dve::cli {

int RunReportingErrors(const std::string& command_name, const std::string& scenario_path,
                       const std::function<int()>& body) {
  try {
    return body();
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
  } catch (const ConfigError& e) {
    std::cerr << scenario_path << ": " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << command_name << ": " << e.what() << "\n";
  }
  return kExitBadInput;
}

}  // namespace dve::cli
