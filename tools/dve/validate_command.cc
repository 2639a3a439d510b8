#include <iostream>
#include <string>

#include "sim/scenario/scenario_yaml.h"
#include "tools/dve/commands.h"

namespace dve::cli {

void AddValidateCommand(CLI::App& app, int& exit_code) {
  CLI::App* command = app.add_subcommand(
      "validate", "Check a scenario file and print it resolved, every default filled in");
  auto scenario_path = std::make_shared<std::string>();
  command->add_option("scenario", *scenario_path, "Scenario YAML file")->required();
  command->callback([scenario_path, &exit_code] {
    try {
      std::cout << ScenarioToYaml(LoadScenarioFile(*scenario_path));
      exit_code = kExitSuccess;
    } catch (const ScenarioError& e) {
      std::cerr << e.what() << "\n";
      exit_code = kExitBadInput;
    }
  });
}

}  // namespace dve::cli
