// The drivers section: which dispersed parameters go with losing the hold. Each parameter
// component gets its hold probability in quantile bins, and the components are ranked by the
// absolute Spearman correlation between the parameter and held (1) / not held (0).
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "analysis/report/chi_square.h"
#include "analysis/report/proportion_bins.h"
#include "analysis/report/rank_correlation.h"
#include "analysis/report/report_campaign.h"
#include "analysis/report/report_html.h"

namespace eglider {
namespace {

constexpr int kBins = 10;

struct Driver {
  std::string name;  // "initial.position x"
  std::string target;
  int component = 0;  // -1 for scalar targets
  std::string units;
  std::vector<double> values;
  RankCorrelation correlation;
  std::vector<ProportionBin> bins;
  Homogeneity homogeneity;
  bool constant = false;
  long long non_finite = 0;  // samples whose value is NaN or infinite: left out of the ranking
};

std::vector<Driver> drivers_of(const CampaignResults& r, const std::vector<bool>& held) {
  std::vector<Driver> drivers;
  for (const DispersedParameter& p : r.parameters) {
    for (int c = 0; c < p.dimension; ++c) {
      Driver d;
      d.target = p.target;
      d.component = p.dimension == 1 ? -1 : c;
      d.name = p.dimension == 1 ? p.target : p.target + " " + "xyz"[c];
      d.units = p.units;
      // Ranks and bins need ordered values: a NaN or infinite value is counted and left out.
      std::vector<bool> held_of_value;
      for (std::size_t i = 0; i < held.size(); ++i) {
        const double value = p.values[i * p.dimension + c];
        if (!std::isfinite(value)) {
          ++d.non_finite;
          continue;
        }
        d.values.push_back(value);
        held_of_value.push_back(held[i]);
      }
      const auto [lo, hi] = std::minmax_element(d.values.begin(), d.values.end());
      d.constant = d.values.empty() || *lo == *hi;
      std::vector<double> held_value(held_of_value.begin(), held_of_value.end());
      d.correlation = spearman_correlation(d.values, held_value);
      if (!d.constant)
        d.bins = quantile_bins(d.values, held_of_value, kBins);
      d.homogeneity = bin_homogeneity(d.bins);
      drivers.push_back(std::move(d));
    }
  }
  // Strongest association first; undefined correlations (constant parameter or outcome) last.
  std::stable_sort(drivers.begin(), drivers.end(), [](const Driver& a, const Driver& b) {
    const double ra = std::isnan(a.correlation.rho) ? -1.0 : std::fabs(a.correlation.rho);
    const double rb = std::isnan(b.correlation.rho) ? -1.0 : std::fabs(b.correlation.rho);
    return ra > rb;
  });
  return drivers;
}

// p-values below the double precision of 1 - P read as a bound, not as 0.
std::string p_value_text(double p) {
  return std::isfinite(p) && p < 1e-15 ? "< 1e-15" : report::number(p, 2);
}

std::string bins_figure(const Driver& d, double overall) {
  plot::MarkerMark points;
  plot::LineMark bars;  // the Wilson interval of each bin, as vertical segments
  for (const ProportionBin& b : d.bins) {
    points.x.push_back(b.mean);
    points.y.push_back(b.fraction.estimate);
    bars.x.insert(bars.x.end(), {b.mean, b.mean, std::nan("")});
    bars.y.insert(bars.y.end(), {b.fraction.low, b.fraction.high, std::nan("")});
  }
  points.label = "hold probability per bin";
  points.size_px = 6.0;
  bars.label = "95% Wilson interval";
  bars.width_px = 1.2;
  plot::LineMark all;
  all.x = {d.bins.front().low, d.bins.back().high};
  all.y = {overall, overall};
  all.color = plot::kGrey;
  all.dash = plot::Dash::kDotted;
  all.label = "all samples";
  plot::Figure figure;
  figure.title = "Hold probability against " + d.name;
  figure.width_px = 460.0;
  figure.height_px = 300.0;
  figure.x.label = d.name + (d.units.empty() || d.units == "1" ? "" : " [" + d.units + "]");
  figure.y.label = "hold probability";
  figure.y.min = 0.0;
  figure.y.max = 1.0;
  figure.legend = plot::LegendPosition::kBottomRight;
  figure.marks = {all, bars, points};
  return report::figure(
      figure, fmt::format("Fraction of samples held in {} bins of {} with equal sample counts "
                          "(quantile bins), plotted at each bin's mean value, with 95% Wilson "
                          "intervals; the dotted line is the hold probability of all samples. "
                          "Spearman rho = {}, Cramér's V = {}.",
                          d.bins.size(), d.name, report::number(d.correlation.rho, 3),
                          report::number(d.homogeneity.cramers_v, 3)));
}

// One visible line per parameter with non-finite values, so a ranking over fewer samples than
// the campaign ran never passes unnoticed.
std::string non_finite_note(const std::vector<Driver>& drivers) {
  std::string names;
  for (const Driver& d : drivers) {
    if (d.non_finite == 0)
      continue;
    names += (names.empty() ? "" : ", ") + d.name + " (" + std::to_string(d.non_finite) + ")";
  }
  if (names.empty())
    return "";
  return report::paragraph(
      fmt::format("Non-finite parameter values (NaN or infinite) left out of the ranking and the "
                  "bins, samples per parameter: {}.",
                  names),
      "data-warning");
}

}  // namespace

ReportSection drivers_section(const CampaignResults& r) {
  ReportSection s;
  s.id = "drivers";
  s.title = "Drivers of hold loss";
  std::vector<bool> held(r.outcome.size());
  for (std::size_t i = 0; i < held.size(); ++i)
    held[i] = r.outcome[i] == 0;
  const std::vector<Driver> drivers = drivers_of(r, held);
  s.numbers["method"] =
      "Spearman rank correlation (average ranks for ties) between each parameter and held = 1 / "
      "not held = 0; 95% interval by Fisher's z transform with standard error 1.06 / sqrt(n - 3) "
      "(Fieller, Hartley and Pearson 1957)";
  s.numbers["bins"] = fmt::format(
      "{} quantile bins, 95% Wilson intervals; Pearson chi-square test of equal hold probability "
      "across the bins, Cramér's V = sqrt(X^2 / n)",
      kBins);
  if (drivers.empty()) {
    s.html += report::paragraph("No dispersed parameters: nothing to rank.");
    s.numbers["parameters"] = nlohmann::ordered_json::array();
    return s;
  }
  s.html += report::paragraph(
      "Each dispersed parameter (vector targets per RIC component) ranked by the absolute "
      "Spearman rank correlation between its value and whether the sample was held (1) or not "
      "(0). A negative rho means larger values go with losing the hold. The 95% interval comes "
      "from Fisher's z transform with the Spearman standard error 1.06 / sqrt(n - 3); an "
      "interval that excludes 0 marks a parameter that drives the outcome at that level. A rank "
      "correlation sees monotone effects only; Pearson's chi-square test of equal hold "
      "probability across the parameter's quantile bins, and its effect size Cramér's V = "
      "sqrt(X^2 / n), also catch a parameter whose both extremes lose the hold (a small rho "
      "with a large V).");
  report::Table table;
  table.caption = "Parameters ranked by |Spearman rho| with hold";
  table.header = {"rank",       "parameter",         "units",       "Spearman rho", "95% interval",
                  "excludes 0", "Cramér's V (bins)", "chi-square p"};
  table.numeric = {true, false, false, true, true, false, true, true};
  nlohmann::ordered_json parameters = nlohmann::ordered_json::array();
  std::string figures;
  for (std::size_t k = 0; k < drivers.size(); ++k) {
    const Driver& d = drivers[k];
    const RankCorrelation& c = d.correlation;
    const bool defined = !std::isnan(c.rho);
    const bool excludes_zero = defined && !std::isnan(c.low) && (c.low > 0.0 || c.high < 0.0);
    table.rows.push_back({std::to_string(k + 1), d.name + (d.constant ? " (constant)" : ""),
                          d.units, report::number(c.rho, 3), report::interval(c.low, c.high, 3),
                          defined ? (excludes_zero ? "yes" : "no") : "undefined",
                          report::number(d.homogeneity.cramers_v, 3),
                          p_value_text(d.homogeneity.p_value)});
    nlohmann::ordered_json bins = nlohmann::ordered_json::array();
    for (const ProportionBin& b : d.bins) {
      bins.push_back({{"low", b.low},
                      {"high", b.high},
                      {"mean", b.mean},
                      {"samples", b.n},
                      {"held", b.successes},
                      {"hold_probability", b.fraction.estimate},
                      {"ci95", {b.fraction.low, b.fraction.high}}});
    }
    nlohmann::ordered_json entry{{"name", d.name}, {"target", d.target}};
    entry["component"] = d.component < 0
                             ? nlohmann::ordered_json(nullptr)
                             : nlohmann::ordered_json(std::string(1, "xyz"[d.component]));
    entry["units"] = d.units;
    entry["spearman_rho"] = report::json_number(c.rho);
    entry["spearman_ci95"] = {report::json_number(c.low), report::json_number(c.high)};
    entry["homogeneity"] = {{"chi_square", report::json_number(d.homogeneity.statistic)},
                            {"dof", d.homogeneity.dof},
                            {"p_value", report::json_number(d.homogeneity.p_value)},
                            {"cramers_v", report::json_number(d.homogeneity.cramers_v)}};
    entry["bins"] = bins;
    entry["non_finite"] = d.non_finite;
    parameters.push_back(entry);
    if (!d.bins.empty())
      figures += bins_figure(d, r.hold_probability);
  }
  s.html += report::render_table(table);
  s.html += non_finite_note(drivers);
  s.html += "<div class=\"figure-grid\">\n" + figures + "</div>\n";
  s.numbers["parameters"] = parameters;
  return s;
}

}  // namespace eglider
