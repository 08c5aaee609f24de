#pragma once
// The /comparison group that `eglider compare --out` adds to the GPU run's results file: how the
// same samples came out on the CPU and the GPU, per sample and in summary, with the tolerance
// the verdict used. Written here and read by the report, so the layout lives in one place
// (docs/results-format.md, docs/reports.md).
#include <hdf5.h>

#include "host/engine/backend_comparison.h"

namespace eglider {

void write_comparison_group(hid_t file, const ComparisonRecord& record);
// InputError naming the object for anything missing; `samples` is the file's sample count.
ComparisonRecord read_comparison_group(hid_t file, long long samples);

}  // namespace eglider
