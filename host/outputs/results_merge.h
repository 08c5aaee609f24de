#pragma once
// eglider merge: the shard files of one run (eglider run --shard I/N) joined into the file one
// process would have written. The shards must be complete, of one campaign, seed, sample count
// and eglider version, and cover every sample exactly once.
#include <string>
#include <vector>

#include "host/engine/outcome_statistics.h"

namespace eglider {

struct MergedResults {
  OutcomeSummary summary;
  int shards = 0;
  double runtime_s = 0.0;  // the shards' run times, summed
};

// InputError naming the shard and what is wrong (another run, a gap, an overlap, incomplete)
// before anything is written; `out` is written through `out`.partial.
MergedResults merge_results_files(const std::vector<std::string>& shards, const std::string& out,
                                  const std::string& command_line);

}  // namespace eglider
