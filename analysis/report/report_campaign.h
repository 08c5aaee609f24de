#pragma once
// The campaign part of the report: one ReportSection per topic, drawn from a results file read
// by read_campaign_results. docs/reports.md describes each section and its statistics.
#include <vector>

#include "analysis/report/report_section.h"
#include "host/outputs/results_file_reader.h"

namespace eglider {

// summary, outcomes, survival, distributions, drivers, comparison (when the file carries
// /comparison) and reproducibility, in that order.
std::vector<ReportSection> campaign_sections(const CampaignResults& results);

ReportSection summary_section(const CampaignResults& results);
ReportSection outcomes_section(const CampaignResults& results);
ReportSection survival_section(const CampaignResults& results);
ReportSection distributions_section(const CampaignResults& results);
ReportSection drivers_section(const CampaignResults& results);
ReportSection comparison_section(const CampaignResults& results);  // needs results.comparison
ReportSection reproducibility_section(const CampaignResults& results);

// Whether sample i counts as an event (hold lost) for the survival curve: held samples are
// censored at the duration; lost_hold, impact, escape and left_field samples lost the hold at
// hold_time; nonfinite and integrator_failure samples are numerical ends, censored at hold_time
// unless they had left the sphere before (hold_time < t_final).
bool hold_lost_event(const CampaignResults& results, std::size_t i);

}  // namespace eglider
