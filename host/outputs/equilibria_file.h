#pragma once
// The outputs of `eglider equilibria`: one JSON document and a self-describing HDF5 file (format
// "eglider-equilibria"), both saying which campaign and field the equilibria belong to and how U
// is defined. docs/analysis.md gives the layout; equilibria_file_reader.h reads it back.
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/analysis_model.h"
#include "analysis/equilibria.h"
#include "host/model/campaign_settings.h"

namespace eglider {

inline constexpr const char* kEquilibriaFormat = "eglider-equilibria";
inline constexpr int kEquilibriaFormatVersion = 1;

struct EquilibriaReport {
  CampaignSettings settings;
  AnalysisModel model;
  std::array<double, 6> region_m;           // the search box: x0, x1, y0, y1, z0, z1 (RIC)
  std::vector<double> charge_to_mass_C_kg;  // the ratios searched, in order
  std::vector<Equilibrium> equilibria;      // every ratio's, in that order
};

nlohmann::ordered_json equilibria_json(const EquilibriaReport& report);
// Written through PATH.partial (host/base/atomic_file.h).
void write_equilibria_file(const std::string& path, const EquilibriaReport& report);

}  // namespace eglider
