#pragma once
#include <string>

#include <CLI/CLI.hpp>

namespace eglider {

struct EquilibriaOptions {
  std::string campaign_path;
  std::string qm;       // --qm, C/kg
  std::string qm_list;  // --qm-list A,B,... in C/kg
  std::string region;   // --region X0,X1,Y0,Y1,Z0,Z1 in RIC metres
  std::string out;      // --out FILE.h5
  bool json = false;
  std::string interpolation;  // --interpolation; empty: the analyses' default
};

// `eglider equilibria`: every grad U = 0 point of a campaign's model in a box, classified
// (analysis/equilibria.h); a table, one JSON document, or an HDF5 file (docs/analysis.md).
void add_equilibria_command(CLI::App& app, EquilibriaOptions& options);
int run_equilibria_command(const EquilibriaOptions& options);

}  // namespace eglider
