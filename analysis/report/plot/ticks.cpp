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

// A nice step m * 10^e, m in {1, 2, 5}.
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

void validate_range(double lo, double hi, int target) {
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi)) {
    throw std::invalid_argument("ticks: need a finite range with lo < hi");
  }
  if (target < 2) {
    throw std::invalid_argument("ticks: need a target of at least two ticks");
  }
}

NiceStep next_larger(const NiceStep& step) {
  if (step.mantissa == 1) {
    return {2, step.exponent};
  }
  if (step.mantissa == 2) {
    return {5, step.exponent};
  }
  return {1, step.exponent + 1};
}

long long first_multiple_from(double lo, const NiceStep& step) {
  return static_cast<long long>(std::ceil(lo / step.value() - kStepSlack));
}
long long last_multiple_to(double hi, const NiceStep& step) {
  return static_cast<long long>(std::floor(hi / step.value() + kStepSlack));
}
long long first_multiple_below(double lo, const NiceStep& step) {
  return static_cast<long long>(std::floor(lo / step.value() + kStepSlack));
}
long long last_multiple_above(double hi, const NiceStep& step) {
  return static_cast<long long>(std::ceil(hi / step.value() - kStepSlack));
}

// Of the 1-2-5 steps from a tenth to ten times (hi - lo) / (target - 1), the one for which
// tick_count(step) comes nearest the target; the smaller step on a tie, since beyond the
// range's own size every larger step widens it to two or three ticks alike.
template <typename TickCount>
NiceStep step_nearest_target(double lo, double hi, int target, TickCount tick_count) {
  validate_range(lo, hi, target);
  const double even_split = (hi - lo) / (target - 1);
  NiceStep step{1, static_cast<int>(std::floor(std::log10(even_split))) - 1};
  NiceStep best = step;
  long long best_miss = -1;
  for (; step.value() <= even_split * 10; step = next_larger(step)) {
    const long long miss = std::llabs(tick_count(step) - target);
    if (best_miss < 0 || miss < best_miss) {
      best = step;
      best_miss = miss;
    }
  }
  return best;
}

}  // namespace

NiceRange nice_range(double lo, double hi, int target) {
  const NiceStep step = step_nearest_target(lo, hi, target, [&](const NiceStep& s) {
    return last_multiple_above(hi, s) - first_multiple_below(lo, s) + 1;
  });
  return {step.multiple(first_multiple_below(lo, step)),
          step.multiple(last_multiple_above(hi, step)), step.value()};
}

std::vector<double> linear_ticks(double lo, double hi, int target) {
  const NiceStep step = step_nearest_target(lo, hi, target, [&](const NiceStep& s) {
    return last_multiple_to(hi, s) - first_multiple_from(lo, s) + 1;
  });
  std::vector<double> ticks;
  for (long long k = first_multiple_from(lo, step); k <= last_multiple_to(hi, step); ++k) {
    ticks.push_back(step.multiple(k));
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
