// ICGEM .gfc coefficient files (the format of the International Centre for Global Earth Models):
// free text, then a header from begin_of_head (optional) to end_of_head with the keys read here,
// then "gfc n m C S [sigma_C sigma_S]" lines. Static fields only: the time-variable keywords of
// ICGEM 2.0 (gfct, trnd, acos, asin) and unnormalised coefficients are refused.
#include <optional>

#include <fmt/format.h>

#include "host/model/harmonic_coefficients.h"
#include "host/model/harmonic_file_lines.h"

namespace eglider {

HarmonicCoefficientSet parse_icgem_harmonics(const std::string& text, const std::string& path) {
  using namespace harmonic_file;
  const std::vector<Line> lines = tokenized_lines(text, 0);
  HarmonicCoefficientSet set;
  set.path = path;
  set.format = "icgem";
  std::size_t i = 0;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (lines[k].tokens[0] == "begin_of_head") {
      i = k + 1;  // what comes before is free text
      break;
    }
  }
  std::optional<double> gm, radius;
  std::optional<int> degree;
  bool ended = false;
  for (; i < lines.size(); ++i) {
    const Line& line = lines[i];
    const std::string& key = line.tokens[0];
    if (key == "end_of_head") {
      ended = true;
      ++i;
      break;
    }
    if (key == "earth_gravity_constant") {
      gm = number(path, line, 1, key);
      if (!(*gm > 0.0))
        fail(path, line.number,
             fmt::format("earth_gravity_constant must be > 0 m^3/s^2 (got {})", *gm));
    } else if (key == "radius") {
      radius = number(path, line, 1, key);
      if (!(*radius > 0.0))
        fail(path, line.number, fmt::format("radius must be > 0 m (got {})", *radius));
    } else if (key == "max_degree") {
      degree = max_degree(path, line, 1);
    } else if (key == "norm") {
      const std::string value = line.tokens.size() > 1 ? line.tokens[1] : "";
      if (value != "fully_normalized") {
        fail(path, line.number,
             fmt::format("norm '{}' is not supported: eglider reads fully_normalized "
                         "coefficients only",
                         value));
      }
    } else if (key == "tide_system") {
      set.tide_system = line.tokens.size() > 1 ? line.tokens[1] : "";
    } else if (key == "gfc" || key == "gfct") {
      fail(path, line.number, "coefficient line inside the header: end_of_head is missing");
    }
    // Other header keys (product_type, modelname, errors, format, key, ...) describe the model.
  }
  if (!ended) {
    fail(path, lines.empty() ? 1 : lines.back().number,
         "no end_of_head line: an ICGEM file has a header ending in end_of_head");
  }
  const int header_end = lines[i - 1].number;
  if (!gm || !radius || !degree) {
    const char* missing = !gm ? "earth_gravity_constant" : !radius ? "radius" : "max_degree";
    fail(path, header_end,
         fmt::format("the header lacks {} (needed: earth_gravity_constant, radius, max_degree)",
                     missing));
  }
  set.gm_m3_s2 = *gm;
  set.reference_radius_m = *radius;
  CoefficientTable table(path, *degree);
  for (; i < lines.size(); ++i) {
    const Line& line = lines[i];
    const std::string& key = line.tokens[0];
    if (key != "gfc") {
      const bool time_variable = key == "gfct" || key == "trnd" || key == "acos" || key == "asin";
      fail(path, line.number,
           fmt::format("keyword '{}' is not supported{}: valid coefficient lines are "
                       "'gfc n m C S [sigma_C sigma_S]'",
                       key, time_variable ? " (time-variable ICGEM 2.0 terms)" : ""));
    }
    if (line.tokens.size() < 5 || line.tokens.size() > 7) {
      fail(path, line.number,
           fmt::format("expected 'gfc n m C S [sigma_C sigma_S]' (got {} fields)",
                       line.tokens.size()));
    }
    const int n = integer(path, line, 1, "degree n", 0, *degree);
    const int m = integer(path, line, 2, "order m", 0, *degree);
    table.set(line, n, m, number(path, line, 3, "C"), number(path, line, 4, "S"));
  }
  table.move_into(&set);
  return set;
}

}  // namespace eglider
