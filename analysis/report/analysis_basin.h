#pragma once
// The report's basin section: a basin campaign's class image (held, impact, escape, captured,
// other, failed, inside body) with the hold sphere, the asteroid and the model's other
// equilibria to scale, its hold-time map, and the class counts.
#include <string>
#include <vector>

#include "analysis/report/report_section.h"

namespace eglider {

// Section id "basin", from results files with a /basin group. InputError naming a bad file.
ReportSection basin_section(const std::vector<std::string>& paths);

}  // namespace eglider
