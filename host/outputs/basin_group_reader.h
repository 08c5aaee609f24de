#pragma once
// The /basin group of a results file (basin_group.h) as the report reads it: the class image
// and the hold times at the pixels it shows, the class counts, and the model's equilibria.
#include <array>
#include <string>
#include <vector>

#include "host/outputs/output_reader.h"

namespace eglider {

struct BasinFile {
  AnalysisFileInfo info;
  std::string campaign, plane, note, axis_names[2];
  int axes[2] = {0, 1};  // the RIC axes of the columns and the rows (ric_axis_index)
  int normal = 2;
  std::vector<double> center_m, hold_center_m;  // hold_center_m empty when not a position
  // From the campaign's resolved settings; NaN where they do not say.
  double hold_radius_m, body_radius_m, duration_s, capture_radius_m;
  hsize_t columns, rows, stride;  // the map's own pixels; stride: one pixel shown in `stride`
  std::vector<std::string> class_names;
  std::vector<long long> counts;      // pixels per class, over the whole map
  SampledImage classes, hold_time_h;  // the pixels shown; hold time NaN inside the body
  double pixel_m[2];
  double extent_m[4];  // the map's edges: the shown pixels' cells, axis0 then axis1, m
  std::vector<std::array<double, 3>> equilibria;
  std::vector<int> equilibrium_classes;  // class_code: 0..2, -1 when unknown
};

// Reads at most `most_nodes_per_axis` pixels along each axis (every stride-th pixel beyond).
// InputError (without the path; callers prefix it) when the file has no readable /basin group.
BasinFile read_basin(const std::string& path, hsize_t most_nodes_per_axis);

}  // namespace eglider
