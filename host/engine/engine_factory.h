#pragma once
// Settings -> engine: the plain-data EngineSettings every backend runs from.
#include "host/model/campaign_settings.h"
#include "kernels/engine/engine_settings.h"

namespace eglider {

EngineSettings make_engine_settings(const CampaignSettings& settings);

}  // namespace eglider
