#pragma once
// Campaign files (TOML) -> resolved CampaignSettings, and the settings back to JSON so that every
// output can say exactly what ran. docs/campaign-format.md documents the keys.
//
// Every problem throws InputError with one line naming the file, line and dotted key:
//   FILE:LINE: KEY: what is wrong (got VALUE)
//   FILE:LINE:COL: TOML syntax error: DESCRIPTION
//   cannot open campaign file 'PATH': REASON
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/base/output_paths.h"
#include "host/model/campaign_settings.h"

namespace eglider {

// Campaign files are a few kilobytes; anything larger than this is refused before it is parsed.
inline constexpr std::size_t kMaxCampaignFileBytes = 1u << 20;

CampaignSettings load_campaign_file(const std::string& path);
// `path`, or the built-in default campaign when it is empty.
CampaignSettings load_campaign_or_default(const std::string& path);
// The built-in default campaign: campaigns/default.toml, compiled in so that `eglider run` works
// from any directory. Messages name it kDefaultCampaignName.
std::string_view default_campaign_toml();
inline constexpr const char* kDefaultCampaignName = "<built-in default>";
// `source_name` names the text in messages; field.file is resolved relative to its directory.
CampaignSettings parse_campaign_toml(std::string_view text, const std::string& source_name);
// The files a campaign reads: the campaign file (none for the built-in default) and the field
// file of field.source = "file". Outputs are checked against them (refuse_output_over_inputs).
std::vector<InputFile> campaign_input_files(const CampaignSettings& settings);
// The resolved settings (defaults filled in), SI units, keys as in the campaign file.
nlohmann::json campaign_to_json(const CampaignSettings& settings);

}  // namespace eglider
