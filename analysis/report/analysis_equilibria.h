#pragma once
// The report's equilibria section: each `eglider equilibria --out` table in full (position,
// altitude, U, class, mode type, the study's 1-D test, Hessian eigenvalues) with the points
// drawn by class in the x-y and x-z planes around the asteroid.
#include <string>
#include <vector>

#include "analysis/report/report_section.h"

namespace eglider {

// Section id "equilibria". InputError naming a file that is not a readable eglider-equilibria
// table.
ReportSection equilibria_section(const std::vector<std::string>& paths);

}  // namespace eglider
