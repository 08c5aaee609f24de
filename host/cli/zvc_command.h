#pragma once
#include <string>

#include <CLI/CLI.hpp>

namespace eglider {

struct ZvcOptions {
  std::string campaign_path;
  std::string charge;  // C; empty: not given (exactly one of charge and qm)
  std::string qm;      // C/kg
  std::string plane = "xy";
  double offset_m = 0.0;
  std::string extent;      // X0,X1,Y0,Y1; empty: the field domain's extent in the plane
  std::string resolution;  // NX,NY; empty: 512,512
  std::string backend;     // empty: the campaign's
  int threads = 0;
  std::string out;
  bool json = false;
  std::string interpolation;  // --interpolation; empty: the analyses' default
};

// `eglider zvc`: the zero-velocity map U on a plane, with the equilibria in it.
void add_zvc_command(CLI::App& app, ZvcOptions& options);
int run_zvc_command(const ZvcOptions& options);

}  // namespace eglider
