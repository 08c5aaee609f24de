#pragma once
// The /comparison group that `eglider compare --out` adds to the GPU run's results file: how the
// same samples came out on the CPU and the GPU, per sample and in summary, with the tolerance
// the verdict used. Written here and read by the report, so the layout lives in one place
// (docs/results-format.md, docs/reports.md).
#include <hdf5.h>

#include <string>
#include <vector>

namespace eglider {

struct ComparisonRecord {
  std::string texture_mode;  // "precise" or "hardware-linear"
  std::string cpu_device, gpu_device;
  double cpu_runtime_s = 0.0, gpu_runtime_s = 0.0;
  // |r_cpu - r_gpu| / |r_cpu| per sample, and |v_cpu - v_gpu| (m/s).
  std::vector<double> position_relative_difference;
  std::vector<double> velocity_difference_m_s;
  std::vector<int> cpu_outcome;  // the CPU run's outcome codes; the file's /samples are the GPU's
  double median_relative_position = 0.0, max_relative_position = 0.0;
  double median_velocity_difference_m_s = 0.0, max_velocity_difference_m_s = 0.0;
  long long outcome_mismatches = 0;
  double tolerance_median_relative_position = 0.0;
  double tolerance_outcome_mismatch_fraction = 0.0;
  bool agree = false;
};

void write_comparison_group(hid_t file, const ComparisonRecord& record);
// InputError naming the object for anything missing; `samples` is the file's sample count.
ComparisonRecord read_comparison_group(hid_t file, long long samples);

}  // namespace eglider
