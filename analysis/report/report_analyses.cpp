#include "analysis/report/report_analyses.h"

#include <algorithm>

#include "analysis/report/analysis_basin.h"
#include "analysis/report/analysis_equilibria.h"
#include "analysis/report/analysis_hover.h"
#include "analysis/report/analysis_sweeps.h"
#include "analysis/report/analysis_zvc.h"
#include "host/base/errors.h"
#include "host/base/hdf5_probe.h"
#include "host/outputs/equilibria_file.h"
#include "host/outputs/hover_file.h"
#include "host/outputs/hover_file_reader.h"
#include "host/outputs/output_reader.h"
#include "host/outputs/results_file.h"
#include "host/outputs/zvc_file.h"

namespace eglider {
namespace {

// Which analysis a file holds, by its root `format` attribute; the results file of a basin
// campaign counts as a basin map.
struct SortedFiles {
  std::vector<std::string> zvc, equilibria, hover, sweeps, basin;
};

void sort_open_file(const std::string& path, SortedFiles* files) {
  OpenAnalysisFile open;
  try {
    open = open_analysis_file(path);
  } catch (const InputError& e) {
    throw InputError(std::string("analysis file: ") + e.what());
  }
  const std::string& format = open.info.format;
  if (format == kZvcFormat) {
    files->zvc.push_back(path);
  } else if (format == kEquilibriaFormat) {
    files->equilibria.push_back(path);
  } else if (format == kHoverFormat) {
    files->hover.push_back(path);
    if (has_hover_sweeps(open.file)) {
      files->sweeps.push_back(path);
    }
  } else if (format == kResultsFormat) {
    if (!h5::is_group(open.file, "basin")) {
      throw InputError("analysis file '" + path +
                       "' is campaign results without a /basin group: give it as the "
                       "report's RESULTS file, not as an analysis");
    }
    files->basin.push_back(path);
  } else {
    throw InputError("analysis file '" + path + "' has format '" + format + "': expected " +
                     kZvcFormat + ", " + kHoverFormat + ", " + kEquilibriaFormat +
                     ", or the results of a basin campaign");
  }
}

void sort_file(const std::string& path, SortedFiles* files) {
  read_hdf5_input(path, [&] { sort_open_file(path, files); });
}

}  // namespace

std::vector<ReportSection> analysis_sections(const std::vector<std::string>& analysis_paths,
                                             const std::string& results_path) {
  SortedFiles files;
  for (const std::string& path : analysis_paths) {
    sort_file(path, &files);
  }
  if (!results_path.empty()) {
    read_hdf5_input(results_path, [&] {
      OpenAnalysisFile open = open_analysis_file(results_path);
      const bool listed =
          std::find(files.basin.begin(), files.basin.end(), results_path) != files.basin.end();
      if (h5::is_group(open.file, "basin") && !listed) {
        files.basin.insert(files.basin.begin(), results_path);
      }
    });
  }
  std::vector<ReportSection> sections;
  if (!files.zvc.empty()) {
    sections.push_back(zvc_section(files.zvc));
  }
  if (!files.equilibria.empty()) {
    sections.push_back(equilibria_section(files.equilibria));
  }
  if (!files.hover.empty()) {
    sections.push_back(hover_section(files.hover));
  }
  if (!files.sweeps.empty()) {
    sections.push_back(sweeps_section(files.sweeps));
  }
  if (!files.basin.empty()) {
    sections.push_back(basin_section(files.basin));
  }
  return sections;
}

}  // namespace eglider
