#pragma once
// An `eglider hover --out` file as the report reads it: the hover curve along the sub-solar line
// and each sweep's curves, with undefined rows (no Q/M hovers) as NaN and code -1.
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/outputs/output_reader.h"

namespace eglider {

struct HoverCurveData {
  std::vector<double> qm_C_kg;     // per point; NaN where no Q/M hovers
  std::vector<double> d2U_dx2_s2;  // NaN likewise
  std::vector<int> stable_1d;      // 1, 0, or -1 where undefined
  std::vector<int> stability;      // 0 stable, 1 gyroscopically_stable, 2 unstable, -1
};

struct HoverSweepData {
  std::string name;  // "radius" or "distance_au"
  std::string unit;  // "m" or "AU"
  double campaign_value;
  std::string held_fixed;
  std::vector<double> values, mean_motion_rad_s, srp_acceleration_m_s2;
  std::vector<HoverCurveData> curves;              // one per value
  std::vector<std::vector<double>> qm_normalized;  // [value][point]; NaN where undefined
};

struct HoverFile {
  AnalysisFileInfo info;
  std::string hover_condition, potential_convention, campaign_name;
  double body_radius_m;  // NaN when the campaign settings do not say
  std::vector<double> x_m;
  HoverCurveData curve;
  std::vector<HoverSweepData> sweeps;  // radius first, then distance, as present
};

// InputError (without the path; callers prefix it) when the layout is not eglider-hover's.
HoverFile read_hover_file(const std::string& path);

bool has_hover_sweeps(hid_t file);

// Runs of consecutive stable rows, never across the body (analysis/hover_curve.h's rule).
// three_d: the 3-D class "stable"; otherwise d2U/dx2 > 0.
std::vector<std::array<double, 2>> stable_ranges(const std::vector<double>& x_m,
                                                 const HoverCurveData& curve, bool three_d);
// [[x0, x1], ...] for report.json.
nlohmann::ordered_json stable_ranges_json(const std::vector<std::array<double, 2>>& ranges);

}  // namespace eglider
