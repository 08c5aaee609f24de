#pragma once
// An `eglider equilibria --out` file (equilibria_file.h) as the report reads it: the table of
// equilibria with the search it came from.
#include <string>
#include <vector>

#include "host/outputs/output_reader.h"

namespace eglider {

struct EquilibriumRow {
  double position_m[3];
  double altitude_m, charge_to_mass_C_kg, potential_m2_s2;
  double eigenvalues_s2[3];
  int equilibrium_class;  // class_code: 0..2, -1 when unknown
  bool stable_1d;
  std::string mode_type;
};

struct EquilibriaFile {
  AnalysisFileInfo info;
  std::string campaign, convention;
  std::vector<double> region_m, searched_qm;
  double body_radius_m;  // NaN when the campaign settings do not say
  std::vector<EquilibriumRow> rows;
};

// InputError (without the path; callers prefix it) when the layout is not eglider-equilibria's.
EquilibriaFile read_equilibria(const std::string& path);

}  // namespace eglider
