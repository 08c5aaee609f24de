// eglider's coefficient format (docs/gravity.md): '#' comments, the three header lines
// reference_radius_m R, gm_m3_s2 GM, max_degree N (any order, each once), then one line
// "n m C S" per coefficient pair; pairs not given are 0. The reader and the writer.
#include <optional>

#include <fmt/format.h>

#include "host/base/atomic_file.h"
#include "host/model/harmonic_coefficients.h"
#include "host/model/harmonic_file_lines.h"

namespace eglider {
namespace {

constexpr const char* kHeaderKeys = "reference_radius_m, gm_m3_s2, max_degree";

}  // namespace

HarmonicCoefficientSet parse_eglider_harmonics(const std::string& text, const std::string& path) {
  using namespace harmonic_file;
  const std::vector<Line> lines = tokenized_lines(text, '#');
  HarmonicCoefficientSet set;
  set.path = path;
  set.format = "eglider";
  std::optional<double> radius, gm;
  std::optional<int> degree;
  std::size_t i = 0;
  for (; i < lines.size() && !(lines[i].tokens[0][0] >= '0' && lines[i].tokens[0][0] <= '9'); ++i) {
    const Line& line = lines[i];
    const std::string& key = line.tokens[0];
    if (line.tokens.size() != 2) {
      fail(
          path, line.number,
          fmt::format("header line '{}': expected KEY VALUE with KEY one of {}", key, kHeaderKeys));
    }
    const auto once = [&](bool given) {
      if (given)
        fail(path, line.number, fmt::format("{} given twice", key));
    };
    if (key == "reference_radius_m") {
      once(radius.has_value());
      radius = number(path, line, 1, key);
      if (!(*radius > 0.0))
        fail(path, line.number, fmt::format("reference_radius_m must be > 0 m (got {})", *radius));
    } else if (key == "gm_m3_s2") {
      once(gm.has_value());
      gm = number(path, line, 1, key);
      if (!(*gm > 0.0))
        fail(path, line.number, fmt::format("gm_m3_s2 must be > 0 m^3/s^2 (got {})", *gm));
    } else if (key == "max_degree") {
      once(degree.has_value());
      degree = max_degree(path, line, 1);
    } else {
      fail(path, line.number,
           fmt::format("unknown header key '{}': valid keys are {}, then lines 'n m C S'", key,
                       kHeaderKeys));
    }
  }
  const int first_data_line =
      i < lines.size() ? lines[i].number : (lines.empty() ? 1 : lines.back().number);
  if (!radius || !gm || !degree) {
    const char* missing = !radius ? "reference_radius_m" : !gm ? "gm_m3_s2" : "max_degree";
    fail(path, first_data_line,
         fmt::format("the header lacks {}: an eglider coefficient file starts with {}", missing,
                     kHeaderKeys));
  }
  set.reference_radius_m = *radius;
  set.gm_m3_s2 = *gm;
  CoefficientTable table(path, *degree);
  for (; i < lines.size(); ++i) {
    const Line& line = lines[i];
    if (line.tokens.size() != 4)
      fail(path, line.number,
           fmt::format("expected 'n m C S' (4 fields, got {})", line.tokens.size()));
    const int n = integer(path, line, 0, "degree n", 0, *degree);
    const int m = integer(path, line, 1, "order m", 0, *degree);
    table.set(line, n, m, number(path, line, 2, "C"), number(path, line, 3, "S"));
  }
  table.move_into(&set);
  return set;
}

void write_eglider_harmonics(const HarmonicCoefficientSet& set, const std::string& path,
                             const std::vector<std::string>& comment) {
  AtomicFile file(path);
  std::ostream& out = file.stream();
  for (const std::string& line : comment)
    out << "# " << line << '\n';
  // fmt's "{}" is the shortest round-trip form, so a file read back gives the same doubles.
  out << fmt::format("reference_radius_m {}\ngm_m3_s2 {}\nmax_degree {}\n# n m C S\n",
                     set.reference_radius_m, set.gm_m3_s2, set.degree);
  for (int n = 0; n <= set.degree; ++n)
    for (int m = 0; m <= n; ++m) {
      const int k = harmonic_index(n, m);
      out << fmt::format("{} {} {} {}\n", n, m, set.c[k], set.s[k]);
    }
  file.commit();
}

}  // namespace eglider
