#include "host/model/harmonic_file_lines.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include <fmt/format.h>

#include "host/base/errors.h"

namespace eglider::harmonic_file {

std::vector<Line> tokenized_lines(const std::string& text, char comment) {
  std::vector<Line> lines;
  std::istringstream in(text);
  std::string raw;
  int number = 0;
  while (std::getline(in, raw)) {
    ++number;
    if (comment != 0) {
      const std::size_t at = raw.find(comment);
      if (at != std::string::npos)
        raw.resize(at);
    }
    Line line{number, {}};
    std::istringstream words(raw);
    std::string word;
    while (words >> word)
      line.tokens.push_back(word);
    if (!line.tokens.empty())
      lines.push_back(std::move(line));
  }
  return lines;
}

void fail(const std::string& path, int line, std::string_view detail) {
  throw InputError(fmt::format("{}:{}: {}", path, line, detail));
}

double number(const std::string& path, const Line& line, std::size_t token, std::string_view what) {
  if (token >= line.tokens.size())
    fail(path, line.number, fmt::format("{}: missing (expected a finite number)", what));
  std::string text = line.tokens[token];
  std::replace(text.begin(), text.end(), 'D', 'e');
  std::replace(text.begin(), text.end(), 'd', 'e');
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(value)) {
    fail(path, line.number,
         fmt::format("{}: expected a finite number (got '{}')", what, line.tokens[token]));
  }
  return value;
}

int integer(const std::string& path, const Line& line, std::size_t token, std::string_view what,
            int low, int high) {
  if (token >= line.tokens.size())
    fail(path, line.number, fmt::format("{}: missing (expected a whole number)", what));
  const std::string& text = line.tokens[token];
  errno = 0;
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0' || errno == ERANGE || value < low || value > high) {
    fail(
        path, line.number,
        fmt::format("{}: expected a whole number from {} to {} (got '{}')", what, low, high, text));
  }
  return static_cast<int>(value);
}

int max_degree(const std::string& path, const Line& line, std::size_t token) {
  return integer(path, line, token, "max_degree", 0, kMaxHarmonicDegree);
}

CoefficientTable::CoefficientTable(const std::string& path, int degree)
    : path_(path), degree_(degree) {
  const std::size_t n = static_cast<std::size_t>(harmonic_index(degree + 1, 0));
  c_.assign(n, 0.0);
  s_.assign(n, 0.0);
  line_of_.assign(n, 0);
  c_[0] = 1.0;  // GM carries the mass: C_00 = 1 whether the file gives it or not
}

void CoefficientTable::set(const Line& line, int n, int m, double c, double s) {
  if (m > n) {
    fail(path_, line.number,
         fmt::format("order m = {} above degree n = {}: valid orders are 0 <= m <= n", m, n));
  }
  const int k = harmonic_index(n, m);
  if (line_of_[k] != 0) {
    fail(path_, line.number,
         fmt::format("C and S of degree {} order {} were already given on line {}", n, m,
                     line_of_[k]));
  }
  if (m == 0 && s != 0.0) {
    fail(path_, line.number,
         fmt::format("S of degree {} order 0 must be 0 (sin(0 lambda) = 0; got {})", n, s));
  }
  if (n == 0 && c != 1.0) {
    fail(path_, line.number, fmt::format("C_00 must be 1 (GM carries the mass; got {})", c));
  }
  line_of_[k] = line.number;
  c_[k] = c;
  s_[k] = s;
}

void CoefficientTable::move_into(HarmonicCoefficientSet* set) {
  set->degree = degree_;
  set->c = std::move(c_);
  set->s = std::move(s_);
}

}  // namespace eglider::harmonic_file
