#pragma once
// The outputs of `eglider hover`: JSON, text tables and a self-describing HDF5 file, all saying
// which field (synthetic or not) and what each sweep holds fixed.
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/hover_curve.h"
#include "host/model/campaign_settings.h"

namespace eglider {

inline constexpr const char* kHoverFormat = "eglider-hover";
inline constexpr int kHoverFormatVersion = 1;

struct HoverSweepResult {
  HoverSweepParameter parameter;
  double campaign_value;  // the campaign's own radius (m) or distance (AU)
  std::vector<HoverSweepCurve> curves;
};

struct HoverReport {
  CampaignSettings settings;
  AnalysisModel model;
  HoverCurveSettings range;
  std::vector<HoverRow> rows;
  std::vector<HoverSweepResult> sweeps;
};

// "radius" or "distance_au": the sweep's name on the command line and in JSON rows.
const char* hover_sweep_name(HoverSweepParameter parameter);

nlohmann::ordered_json hover_json(const HoverReport& report);
void print_hover_tables(std::ostream& out, const HoverReport& report);
// Written through PATH.partial (host/base/atomic_file.h).
void write_hover_file(const std::string& path, const HoverReport& report);

}  // namespace eglider
