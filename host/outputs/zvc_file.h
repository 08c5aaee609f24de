#pragma once
// The zero-velocity map as a self-describing HDF5 file (format "eglider-zvc"), written through
// PATH.partial so a failed run leaves no complete-looking file. docs/analysis.md gives the layout.
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/zero_velocity_map.h"

namespace eglider {

inline constexpr const char* kZvcFormat = "eglider-zvc";
inline constexpr int kZvcFormatVersion = 1;

// `field` is describe_field's JSON of the campaign's field (its synthetic flag included).
void write_zero_velocity_map_file(const std::string& path, const ZeroVelocityMap& map,
                                  const std::string& campaign_path,
                                  const nlohmann::ordered_json& field);

}  // namespace eglider
