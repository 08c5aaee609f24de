#pragma once
// The report's analysis sections: zero-velocity maps, equilibria, hover curves and their sweeps
// (from the files eglider zvc / equilibria / hover --out write) and the basin map of a basin
// campaign's results file.
#include <string>
#include <vector>

#include "analysis/report/report_section.h"

namespace eglider {

// One or more sections per analysis file, recognised by its root `format` attribute (ids zvc,
// equilibria, hover, sweeps), then the basin section when results_path holds a /basin group.
// An empty results_path skips the basin. InputError naming the file for a file that is not an
// eglider analysis output or cannot be read.
std::vector<ReportSection> analysis_sections(const std::vector<std::string>& analysis_paths,
                                             const std::string& results_path);

}  // namespace eglider
