// The survival section: the Kaplan-Meier estimate of the hold time, censored at the duration.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "analysis/report/kaplan_meier.h"
#include "analysis/report/report_campaign.h"
#include "analysis/report/report_html.h"

namespace eglider {
namespace {

constexpr int kCurvePoints = 101;  // report.json's curve: every 1 % of the duration

// Hours read better than 86400 s; short campaigns stay in seconds.
struct TimeUnit {
  double seconds;
  const char* name;
};
TimeUnit time_unit(double duration_s) {
  return duration_s >= 7200.0 ? TimeUnit{3600.0, "h"} : TimeUnit{1.0, "s"};
}

std::string time_text(double t_s, TimeUnit unit) {
  return report::number(t_s / unit.seconds, 4) + " " + unit.name;
}

// 0 when no value is finite: the curve is then empty and the figure spans nothing.
double largest_finite(const std::vector<double>& values) {
  double largest = 0.0;
  for (double v : values) {
    if (std::isfinite(v))
      largest = std::max(largest, v);
  }
  return largest;
}

}  // namespace

ReportSection survival_section(const CampaignResults& r) {
  ReportSection s;
  s.id = "survival";
  s.title = "Hold-time survival";
  std::vector<bool> event(r.hold_time_s.size());
  long long numerical_censored = 0;
  for (std::size_t i = 0; i < event.size(); ++i) {
    event[i] = hold_lost_event(r, i);
    numerical_censored += std::isfinite(r.hold_time_s[i]) && !event[i] && r.outcome[i] != 0;
  }
  const KaplanMeierCurve curve = kaplan_meier(r.hold_time_s, event);
  double duration_s = report::json_double(r.resolved, {"propagation", "duration"});
  if (!std::isfinite(duration_s))
    duration_s = largest_finite(r.hold_time_s);
  const TimeUnit unit = time_unit(duration_s);

  plot::StepMark step;
  plot::BandMark band;
  band.steps = true;
  band.label = "95% band (log-log)";
  step.label = "Kaplan-Meier S(t)";
  const auto add = [&](double t_s, double survival, double lower, double upper) {
    step.x.push_back(t_s / unit.seconds);
    step.y.push_back(survival);
    band.x.push_back(t_s / unit.seconds);
    band.lower.push_back(lower);
    band.upper.push_back(upper);
  };
  add(0.0, 1.0, 1.0, 1.0);
  for (const KaplanMeierStep& k : curve.steps)
    add(k.time, k.survival, k.lower, k.upper);
  const KaplanMeierStep end = survival_at(curve, duration_s);
  add(std::max(duration_s, curve.steps.empty() ? 0.0 : curve.steps.back().time), end.survival,
      end.lower, end.upper);

  plot::Figure figure;
  figure.title = "Hold-time survival";
  figure.x.label = std::string("time [") + unit.name + "]";
  figure.x.min = 0.0;
  figure.x.max = duration_s / unit.seconds;
  figure.y.label = "P(still held)";
  figure.y.min = 0.0;
  figure.y.max = 1.0;
  figure.legend = plot::LegendPosition::kBottomLeft;
  plot::LineMark half;
  half.x = {0.0, duration_s / unit.seconds};
  half.y = {0.5, 0.5};
  half.color = plot::kGrey;
  half.dash = plot::Dash::kDotted;
  half.width_px = 1.0;
  half.label = "S = 0.5";
  figure.marks = {band, step, half};
  if (curve.median) {
    plot::MarkerMark median;
    median.x = {*curve.median / unit.seconds};
    median.y = {0.5};
    median.shape = plot::MarkerShape::kDiamond;
    median.color = plot::okabe_ito(1);
    median.label = "median";
    figure.marks.push_back(median);
  }

  const long long censored = curve.subjects - curve.events;
  std::string median_text =
      curve.median
          ? fmt::format("Median hold time {} (95% interval [{}, {}]).",
                        time_text(*curve.median, unit),
                        curve.median_lower ? time_text(*curve.median_lower, unit) : "not reached",
                        curve.median_upper ? time_text(*curve.median_upper, unit) : "not reached")
          : "Median hold time: not reached (S stays above 0.5 for the whole duration).";
  s.html += report::paragraph(fmt::format(
      "{} samples: {} lost the hold (events), {} censored ({} still held at the duration {}, {} "
      "ended numerically inside the hold sphere). S at the duration {}, 95% interval {}. {}",
      curve.subjects, curve.events, censored, censored - numerical_censored,
      time_text(duration_s, unit), numerical_censored, report::number(end.survival, 4),
      report::interval(end.lower, end.upper), median_text));
  if (curve.non_finite > 0) {
    s.html += report::paragraph(
        fmt::format(
            "{} of {} samples have a hold time that is NaN or infinite (a corrupted or non-finite "
            "results file): they are left out of the survival estimate.",
            curve.non_finite, curve.subjects + curve.non_finite),
        "data-warning");
  }
  s.html += report::figure(
      figure,
      std::string(
          "Kaplan-Meier estimate of the probability that a sample is still inside the hold "
          "sphere at time t (hold_time of every sample that lost the hold is an event; samples "
          "still held at the end are censored at the duration), with its pointwise 95% "
          "confidence band (Greenwood variance, log-log transform).") +
          (curve.median ? " The diamond marks the median, where S crosses 0.5." : ""));

  nlohmann::ordered_json times = nlohmann::ordered_json::array(), survival = times, lower = times,
                         upper = times;
  for (int k = 0; k < kCurvePoints; ++k) {
    const double t = duration_s * k / (kCurvePoints - 1);
    const KaplanMeierStep at = survival_at(curve, t);
    times.push_back(t);
    survival.push_back(at.survival);
    lower.push_back(at.lower);
    upper.push_back(at.upper);
  }
  const auto optional_time = [](const std::optional<double>& t) {
    return t ? nlohmann::ordered_json(*t) : nlohmann::ordered_json(nullptr);
  };
  s.numbers["subjects"] = curve.subjects;
  s.numbers["events"] = curve.events;
  s.numbers["censored"] = censored;
  s.numbers["censored_numerical"] = numerical_censored;
  s.numbers["non_finite_hold_time"] = curve.non_finite;
  s.numbers["duration_s"] = duration_s;
  s.numbers["survival_at_duration"] = end.survival;
  s.numbers["survival_at_duration_ci95"] = {end.lower, end.upper};
  s.numbers["median_hold_time_s"] = optional_time(curve.median);
  s.numbers["median_hold_time_ci95_s"] = {optional_time(curve.median_lower),
                                          optional_time(curve.median_upper)};
  s.numbers["band"] = "pointwise 95%, Greenwood variance, log-log transform";
  s.numbers["curve"] = {
      {"time_s", times}, {"survival", survival}, {"lower", lower}, {"upper", upper}};
  return s;
}

}  // namespace eglider
