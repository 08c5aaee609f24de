#include "analysis/report/report_campaign.h"

#include "kernels/engine/sample_result.h"

namespace eglider {

std::vector<ReportSection> campaign_sections(const CampaignResults& results) {
  std::vector<ReportSection> sections;
  sections.push_back(summary_section(results));
  sections.push_back(outcomes_section(results));
  sections.push_back(survival_section(results));
  sections.push_back(distributions_section(results));
  sections.push_back(drivers_section(results));
  if (results.comparison)
    sections.push_back(comparison_section(results));
  sections.push_back(reproducibility_section(results));
  return sections;
}

bool hold_lost_event(const CampaignResults& results, std::size_t i) {
  switch (static_cast<SampleOutcome>(results.outcome[i])) {
    case SampleOutcome::kHeld:
      return false;
    case SampleOutcome::kNonFinite:
    case SampleOutcome::kIntegratorFailure:
      return results.hold_time_s[i] < results.t_final_s[i];
    default:
      return true;
  }
}

}  // namespace eglider
