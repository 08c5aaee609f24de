#include "default_campaign.h"
#include "host/model/campaign_loader.h"

namespace eglider {

std::string_view default_campaign_toml() {
  return kDefaultCampaignToml;
}

CampaignSettings load_campaign_or_default(const std::string& path) {
  return path.empty() ? parse_campaign_toml(kDefaultCampaignToml, kDefaultCampaignName)
                      : load_campaign_file(path);
}

}  // namespace eglider
