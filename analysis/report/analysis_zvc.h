#pragma once
// The report's zero-velocity section: each `eglider zvc --out` map as filled contours of U with
// the zero-velocity curve through every equilibrium in the plane, the equilibria by class and
// the asteroid to scale.
#include <string>
#include <vector>

#include "analysis/report/report_section.h"

namespace eglider {

// Section id "zvc", one figure and one table per file. InputError naming a file that is not a
// readable eglider-zvc map.
ReportSection zvc_section(const std::vector<std::string>& paths);

}  // namespace eglider
