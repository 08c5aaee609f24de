#pragma once
// HTML pieces particular to the analysis sections (the shared ones are report_html.h): where each
// analysis file came from, and stable ranges as text.
#include <array>
#include <string>
#include <vector>

#include "host/outputs/output_reader.h"

namespace eglider {

// "[-56, -17.5] m, [14.7, 15.4] m", or "none".
std::string ranges_text(const std::vector<std::array<double, 2>>& ranges_m);

// One paragraph: the file, what wrote it and when, and its field, with a SYNTHETIC mark when the
// field was made up.
std::string provenance_html(const AnalysisFileInfo& info);

}  // namespace eglider
