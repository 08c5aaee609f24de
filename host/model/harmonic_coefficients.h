#pragma once
// Spherical-harmonics coefficient files (docs/gravity.md): eglider's own text format and the
// ICGEM .gfc format, both read into one coefficient set, and the writer of eglider's. Every problem
// is an InputError of one line naming the file, the line and what is valid.
#include <string>
#include <vector>

#include "kernels/physics/spherical_harmonics.h"

namespace eglider {

struct HarmonicCoefficientSet {
  std::string path;
  std::string format;  // "eglider" or "icgem"
  double gm_m3_s2 = 0.0;
  double reference_radius_m = 0.0;
  int degree = 0;
  std::string tide_system;  // ICGEM's tide_system, empty for eglider files
  // Fully normalised, packed by harmonic_index(n, m); C_00 = 1 (GM carries the mass).
  std::vector<double> c, s;

  // The kernels' view; valid while this set lives.
  HarmonicCoefficients view() const {
    return {gm_m3_s2, reference_radius_m, degree, c.data(), s.data()};
  }
};

// By name: ".gfc" is ICGEM, anything else eglider's format.
HarmonicCoefficientSet load_harmonic_coefficients(const std::string& path);
HarmonicCoefficientSet parse_eglider_harmonics(const std::string& text, const std::string& path);
HarmonicCoefficientSet parse_icgem_harmonics(const std::string& text, const std::string& path);

// eglider's format through a .partial file (InputError when it cannot be written): `comment`
// lines first, each after "# ", then every pair 0 <= m <= n <= degree on a line of its own, the
// numbers as the shortest text that reads back to the same double.
void write_eglider_harmonics(const HarmonicCoefficientSet& set, const std::string& path,
                             const std::vector<std::string>& comment);

}  // namespace eglider
