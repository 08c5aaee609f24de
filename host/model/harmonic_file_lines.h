#pragma once
// What both coefficient-file parsers share: the lines of a file as tokens, numbers read strictly,
// one-line errors "FILE:LINE: detail", and the coefficient table they fill.
#include <string>
#include <string_view>
#include <vector>

#include "host/model/harmonic_coefficients.h"

namespace eglider::harmonic_file {

struct Line {
  int number;                       // 1-based
  std::vector<std::string> tokens;  // whitespace-separated, comments removed
};

// Splits on newlines; text from `comment` (when not 0) to the end of a line is dropped.
std::vector<Line> tokenized_lines(const std::string& text, char comment);

[[noreturn]] void fail(const std::string& path, int line, std::string_view detail);

// A finite number (Fortran's 'D' exponent accepted, as ICGEM files write it), else fail naming
// `what`.
double number(const std::string& path, const Line& line, std::size_t token, std::string_view what);
// A whole number in [low, high], else fail naming `what`.
int integer(const std::string& path, const Line& line, std::size_t token, std::string_view what,
            int low, int high);
// The degree bound checked before allocating: 0 .. kMaxHarmonicDegree.
int max_degree(const std::string& path, const Line& line, std::size_t token);

// Sets C_nm and S_nm once each (duplicates, S_n0 != 0 and a C_00 other than 1 refused).
class CoefficientTable {
 public:
  CoefficientTable(const std::string& path, int degree);
  void set(const Line& line, int n, int m, double c, double s);
  void move_into(HarmonicCoefficientSet* set);

 private:
  const std::string& path_;
  int degree_;
  std::vector<double> c_, s_;
  std::vector<int> line_of_;  // where each (n, m) was given, 0 when not yet
};

}  // namespace eglider::harmonic_file
