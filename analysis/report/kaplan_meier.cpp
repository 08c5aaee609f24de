#include "analysis/report/kaplan_meier.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace eglider {
namespace {

// The log-log band: with v = sum d / (n (n - d)) / (ln S)^2 the variance of log(-log S) by the
// delta method, the band is S^exp(+-z sqrt v). Undefined at S = 1 (before any event, where the
// curve is exact) and at S = 0 (where it is exact too): both ends collapse there.
void set_band(KaplanMeierStep& step, double greenwood_sum, double z) {
  if (step.survival >= 1.0 || step.survival <= 0.0) {
    step.lower = step.upper = step.survival;
    return;
  }
  const double log_s = std::log(step.survival);
  const double se = std::sqrt(greenwood_sum) / std::fabs(log_s);
  step.lower = std::pow(step.survival, std::exp(z * se));
  step.upper = std::pow(step.survival, std::exp(-z * se));
}

std::optional<double> first_time_at_or_below(const std::vector<KaplanMeierStep>& steps,
                                             double KaplanMeierStep::*value, double level) {
  for (const KaplanMeierStep& step : steps) {
    if (step.*value <= level)
      return step.time;
  }
  return std::nullopt;
}

}  // namespace

KaplanMeierCurve kaplan_meier(const std::vector<double>& time, const std::vector<bool>& event,
                              double z) {
  if (time.size() != event.size())
    throw std::invalid_argument("kaplan_meier: time and event differ in length");
  // Only finite times are ordered: a NaN breaks the sort's ordering and never equals itself,
  // which would stall the loop over tied times below.
  std::vector<std::size_t> order;
  order.reserve(time.size());
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (std::isfinite(time[i]))
      order.push_back(i);
  }
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return time[a] < time[b]; });

  KaplanMeierCurve curve;
  curve.subjects = static_cast<long long>(order.size());
  curve.non_finite = static_cast<long long>(time.size() - order.size());
  long long at_risk = curve.subjects;
  double survival = 1.0;
  double greenwood_sum = 0.0;
  for (std::size_t i = 0; i < order.size();) {
    const double t = time[order[i]];
    long long events = 0;
    long long leaving = 0;
    for (; i < order.size() && time[order[i]] == t; ++i) {
      events += event[order[i]] ? 1 : 0;
      ++leaving;
    }
    if (events > 0) {
      const double n = static_cast<double>(at_risk);
      const double d = static_cast<double>(events);
      survival *= 1.0 - d / n;
      greenwood_sum +=
          events < at_risk ? d / (n * (n - d)) : std::numeric_limits<double>::infinity();
      KaplanMeierStep step;
      step.time = t;
      step.at_risk = at_risk;
      step.events = events;
      step.survival = survival;
      step.greenwood_variance = survival * survival * greenwood_sum;
      if (survival <= 0.0)
        step.greenwood_variance = 0.0;  // S = 0 is exact once everyone at risk had the event
      set_band(step, greenwood_sum, z);
      curve.steps.push_back(step);
      curve.events += events;
    }
    at_risk -= leaving;
  }
  curve.median = first_time_at_or_below(curve.steps, &KaplanMeierStep::survival, 0.5);
  // The lower band reaches 0.5 first: it gives the interval's lower end.
  curve.median_lower = first_time_at_or_below(curve.steps, &KaplanMeierStep::lower, 0.5);
  curve.median_upper = first_time_at_or_below(curve.steps, &KaplanMeierStep::upper, 0.5);
  return curve;
}

KaplanMeierStep survival_at(const KaplanMeierCurve& curve, double t) {
  const auto after =
      std::upper_bound(curve.steps.begin(), curve.steps.end(), t,
                       [](double value, const KaplanMeierStep& step) { return value < step.time; });
  if (after == curve.steps.begin()) {
    KaplanMeierStep start;
    start.time = t;
    start.at_risk = curve.subjects;
    return start;
  }
  return *(after - 1);
}

}  // namespace eglider
