#include "analysis/report/plot/ticks.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace eglider::plot {
namespace {

constexpr double kStepSlack = 1e-9;  // of a step: ranges that are already nice keep their ends

// 10^e computed by exact multiplications (exact up to 10^22), so 1 / 10^3 rounds to 0.001.
double power_of_ten(int exponent) {
  double power = 1.0;
  for (int i = 0; i < std::abs(exponent); ++i) {
    power *= 10.0;
  }
  return exponent < 0 ? 1.0 / power : power;
}

// A nice step m * 10^e, m in {1, 2, 5, 10}.
struct NiceStep {
  int mantissa = 1;
  int exponent = 0;
  double value() const { return mantissa * power_of_ten(exponent); }
  // k steps, with k * m an exact integer scaled once by the power of ten.
  double multiple(long long k) const {
    const double count = static_cast<double>(k * mantissa);
    return exponent < 0 ? count / power_of_ten(-exponent) : count * power_of_ten(exponent);
  }
};

// Heckbert's nicenum: the nice number closest to x (round) or the smallest one >= x.
NiceStep nice_number(double x, bool round) {
  const int exponent = static_cast<int>(std::floor(std::log10(x)));
  const double fraction = x / power_of_ten(exponent);
  int mantissa;
  if (round) {
    mantissa = fraction < 1.5 ? 1 : fraction < 3.0 ? 2 : fraction < 7.0 ? 5 : 10;
  } else {
    mantissa = fraction <= 1.0 ? 1 : fraction <= 2.0 ? 2 : fraction <= 5.0 ? 5 : 10;
  }
  if (mantissa == 10) {
    return {1, exponent + 1};
  }
  return {mantissa, exponent};
}

void validate_range(double lo, double hi, int target) {
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi)) {
    throw std::invalid_argument("ticks: need a finite range with lo < hi");
  }
  if (target < 2) {
    throw std::invalid_argument("ticks: need a target of at least two ticks");
  }
}

// Heckbert's step: the nice number nearest a nice range's (target - 1)th part.
NiceStep nice_step(double lo, double hi, int target) {
  validate_range(lo, hi, target);
  const double range = nice_number(hi - lo, false).value();
  return nice_number(range / (target - 1), true);
}

}  // namespace

NiceRange nice_range(double lo, double hi, int target) {
  const NiceStep step = nice_step(lo, hi, target);
  const auto first = static_cast<long long>(std::floor(lo / step.value() + kStepSlack));
  const auto last = static_cast<long long>(std::ceil(hi / step.value() - kStepSlack));
  return {step.multiple(first), step.multiple(last), step.value()};
}

std::vector<double> linear_ticks(double lo, double hi, int target) {
  validate_range(lo, hi, target);
  // Heckbert's step suits his widened range; inside a given range it can leave a single tick
  // (-192 .. 448 by 500). So try the 1-2-5 steps from a tenth to ten times the step that divides
  // the range into target - 1 parts, and keep the one whose tick count is nearest the target,
  // the larger step on a tie.
  const double raw = (hi - lo) / (target - 1);
  NiceStep step{1, static_cast<int>(std::floor(std::log10(raw))) - 1};
  NiceStep best = step;
  long long best_miss = -1;
  const auto first_of = [&](const NiceStep& s) {
    return static_cast<long long>(std::ceil(lo / s.value() - kStepSlack));
  };
  const auto last_of = [&](const NiceStep& s) {
    return static_cast<long long>(std::floor(hi / s.value() + kStepSlack));
  };
  while (step.value() <= raw * 10) {
    const long long miss = std::llabs(last_of(step) - first_of(step) + 1 - target);
    if (best_miss < 0 || miss <= best_miss) {
      best = step;
      best_miss = miss;
    }
    step = step.mantissa == 1   ? NiceStep{2, step.exponent}
           : step.mantissa == 2 ? NiceStep{5, step.exponent}
                                : NiceStep{1, step.exponent + 1};
  }
  std::vector<double> ticks;
  for (long long k = first_of(best); k <= last_of(best); ++k) {
    ticks.push_back(best.multiple(k));
  }
  return ticks;
}

std::vector<double> log_ticks(double lo, double hi, int most) {
  if (!(lo > 0.0) || !(lo < hi)) {
    throw std::invalid_argument("log ticks: need 0 < lo < hi");
  }
  const auto first = static_cast<int>(std::ceil(std::log10(lo) - kStepSlack));
  const auto last = static_cast<int>(std::floor(std::log10(hi) + kStepSlack));
  if (last - first < 1) {
    return linear_ticks(lo, hi, most);
  }
  int stride = 1;
  while ((last - first) / stride + 1 > most) {
    ++stride;
  }
  std::vector<double> ticks;
  for (int exponent = first; exponent <= last; exponent += stride) {
    ticks.push_back(power_of_ten(exponent));
  }
  return ticks;
}

std::vector<double> log_minor_ticks(double lo, double hi) {
  constexpr double kMostDecades = 6.0;
  std::vector<double> ticks;
  if (std::log10(hi / lo) > kMostDecades) {
    return ticks;
  }
  for (int exponent = static_cast<int>(std::floor(std::log10(lo)));
       exponent <= static_cast<int>(std::floor(std::log10(hi))); ++exponent) {
    for (int multiple = 2; multiple <= 9; ++multiple) {
      const double tick = multiple * power_of_ten(exponent);
      if (tick >= lo && tick <= hi) {
        ticks.push_back(tick);
      }
    }
  }
  return ticks;
}

void widen_to_decades(double* lo, double* hi) {
  *lo = power_of_ten(static_cast<int>(std::floor(std::log10(*lo) + kStepSlack)));
  *hi = power_of_ten(static_cast<int>(std::ceil(std::log10(*hi) - kStepSlack)));
  if (*lo == *hi) {
    *hi *= 10.0;
  }
}

}  // namespace eglider::plot
