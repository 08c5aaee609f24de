#include "host/cli/validate_command.h"

#include <iostream>
#include <nlohmann/json.hpp>

#include "host/cli/cli.h"
#include "host/model/campaign_loader.h"
#include "host/model/model_factory.h"

namespace eglider {

void add_validate_command(CLI::App& app, ValidateOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "validate", "Check a campaign file and print its resolved configuration as JSON");
  cmd->add_option("campaign", options.campaign_path, "Campaign file (TOML)")->required();
}

int run_validate_command(const ValidateOptions& options) {
  const CampaignSettings settings = load_campaign_file(options.campaign_path);
  make_campaign_field(settings);  // a bad field file or model parameter fails here too
  std::cout << campaign_to_json(settings).dump(2) << '\n';
  return kExitSuccess;
}

}  // namespace eglider
