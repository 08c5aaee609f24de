// The outcomes section: how the samples ended, and the hold probability with its interval.
#include <fmt/format.h>

#include "analysis/report/proportion_bins.h"
#include "analysis/report/report_campaign.h"
#include "analysis/report/report_html.h"

namespace eglider {

ReportSection outcomes_section(const CampaignResults& r) {
  ReportSection s;
  s.id = "outcomes";
  s.title = "Outcomes";
  const long long n = r.samples();
  const double low = r.hold_probability_ci95[0];
  const double high = r.hold_probability_ci95[1];
  s.html += "<p class=\"headline\">Hold probability <strong>" +
            report::escape_html(report::number(r.hold_probability, 4)) +
            "</strong>, 95% Wilson interval " + report::escape_html(report::interval(low, high)) +
            " (" + report::escape_html(fmt::format("{} of {} samples held", r.counts[0], n)) +
            ")</p>\n";

  plot::BarMark bars;
  report::Table table;
  table.caption = "Samples per outcome; intervals are 95% Wilson score intervals";
  table.header = {"outcome", "count", "fraction", "95% interval"};
  table.numeric = {false, true, true, true};
  nlohmann::ordered_json counts, fractions, intervals;
  for (std::size_t k = 0; k < r.outcome_names.size(); ++k) {
    const ProportionInterval p = wilson_95(r.counts[k], n);
    bars.categories.push_back(r.outcome_names[k]);
    bars.values.push_back(static_cast<double>(r.counts[k]));
    bars.colors.push_back(report::outcome_color(static_cast<int>(k)));
    table.rows.push_back({r.outcome_names[k], std::to_string(r.counts[k]),
                          report::percent(p.estimate), report::interval(p.low, p.high)});
    counts[r.outcome_names[k]] = r.counts[k];
    fractions[r.outcome_names[k]] = p.estimate;
    intervals[r.outcome_names[k]] = {p.low, p.high};
  }
  plot::Figure figure;
  figure.title = "Samples per outcome";
  figure.x.label = "outcome";
  figure.y.label = "samples";
  figure.y.min = 0.0;
  figure.legend = plot::LegendPosition::kNone;
  figure.marks.push_back(bars);
  s.html += report::figure(
      figure, fmt::format("How the {} samples ended: held (inside the hold sphere for the whole "
                          "duration), lost_hold (left it, then ran to the duration), or a terminal "
                          "event. Counts above the bars.",
                          n));
  s.html += report::render_table(table);

  s.numbers["samples"] = n;
  s.numbers["counts"] = counts;
  s.numbers["fractions"] = fractions;
  s.numbers["fraction_ci95"] = intervals;
  s.numbers["hold_probability"] = r.hold_probability;
  s.numbers["hold_probability_ci95"] = {low, high};
  s.numbers["interval_method"] = "Wilson score, 95%";
  return s;
}

}  // namespace eglider
