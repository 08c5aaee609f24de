#pragma once
// [[dispersion]] tables -> validated DispersionSpec, resolved: every parameter expanded to the
// target's dimension and the mean filled in from the nominal settings when not given.
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "host/model/campaign_settings.h"

namespace eglider {

// `tables` may be null (no dispersion). `nominal` holds every other section, already resolved.
std::vector<DispersionSpec> parse_dispersions(const toml::array* tables,
                                              const CampaignSettings& nominal,
                                              const std::string& source);

}  // namespace eglider
