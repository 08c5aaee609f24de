#pragma once
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace eglider {

struct BodyOptions {
  std::string shape = "ellipsoid";
  std::vector<double> semi_axes{20.0, 12.0, 10.0};
  std::vector<double> lobe1{12.0, 10.0, 9.0};
  std::vector<double> lobe2{9.0, 8.0, 7.0};
  double separation_m = 16.0;
  int rings = 32;
  int segments = 32;
  std::string output;
  std::string input;
  std::string units = "m";
  double density_kg_m3 = 0.0;
  bool json = false;
  int degree = 0;
  double gm_m3_s2 = 0.0;
  double reference_radius_m = 0.0;  // 0: not given, the shape's farthest vertex
};

// `eglider body generate | info | harmonics`: shape models eglider writes itself, what a shape
// file holds, and the spherical-harmonic coefficients of its constant-density polyhedron.
void add_body_command(CLI::App& app, BodyOptions& options);
int run_body_command(const CLI::App& app, const BodyOptions& options);

}  // namespace eglider
