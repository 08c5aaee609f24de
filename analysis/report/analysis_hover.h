#pragma once
// The report's hover section: for each `eglider hover --out` file, the charge-to-mass ratio that
// hovers along the sub-solar line with its stable and unstable points, d2U/dx2 (the study's 1-D
// test), and the stable ranges.
#include <string>
#include <vector>

#include "analysis/report/report_section.h"

namespace eglider {

// Section id "hover". InputError naming a file that is not a readable eglider-hover file.
ReportSection hover_section(const std::vector<std::string>& paths);

}  // namespace eglider
