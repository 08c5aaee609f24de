#pragma once
// The one rule that turns a campaign's or command's backend choice into "run on the GPU or not",
// shared by the engine and the analyses.
#include <string>

#include "host/model/campaign_settings.h"

namespace eglider {

// True to run on the GPU (`device` gets its name): `gpu` and `auto` with a device present.
// InputError when `gpu` is asked for and this build or machine has none.
bool use_gpu_backend(BackendChoice choice, std::string* device);

}  // namespace eglider
