#pragma once
// The report's sweeps section: the study's Figs. 12 and 15, the hover Q/M normalised by the
// campaign's at the same x, one line per spacecraft radius and one per heliocentric distance,
// with what each sweep holds fixed.
#include <string>
#include <vector>

#include "analysis/report/report_section.h"

namespace eglider {

// Section id "sweeps", from the hover files that carry sweeps. InputError naming a bad file.
ReportSection sweeps_section(const std::vector<std::string>& paths);

}  // namespace eglider
