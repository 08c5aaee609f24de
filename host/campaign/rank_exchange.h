#pragma once
// How the ranks of an MPI job share a campaign's samples: rank 0 hands out units (contiguous
// sample ranges) one at a time, to the next rank that asks, so fast and slow ranks (a GPU, a
// busy node) all stay busy, and collects every finished unit to write it. Rank 0 computes units
// too, on a second thread.
#include <functional>
#include <vector>

#include "host/engine/sample_batch.h"
#include "host/engine/sample_runner.h"

namespace eglider {

// Samples [first, first + count) of the campaign.
struct SampleRange {
  long long first = 0;
  long long count = 0;
};

// Called on rank 0's main thread with each finished unit, in the order units finish.
using UnitDone =
    std::function<void(long long first, const SampleOutputs& outputs, const OutcomeCounts& counts)>;

// One process: computes the units on a second thread, a unit ahead of the writing, and passes
// each to `done` on this thread, in order; `progress` gets the samples computed so far.
void run_units_overlapped(SampleRunner& runner, const std::vector<SampleRange>& units,
                          const UnitDone& done, const ProgressCallback& progress);
// Rank 0 of a job of two or more ranks.
void coordinate_units(SampleRunner& runner, const std::vector<SampleRange>& units,
                      const UnitDone& done);
// Every other rank: runs the units rank 0 hands out until it says stop.
void serve_units(SampleRunner& runner);

}  // namespace eglider
