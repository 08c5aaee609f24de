#pragma once
// eglider run as a stream of chunks: the samples of the campaign (or of one shard of it) run a
// chunk at a time and each finished chunk is committed to the results file, so host memory is
// bounded by the chunk, not by the sample count, and a killed run resumes from its last commit.
// On an MPI job every rank calls run_streamed_campaign; rank 0 writes the one file.
#include <functional>
#include <string>

#include "host/campaign/rank_exchange.h"
#include "host/engine/campaign_runner.h"
#include "host/engine/outcome_statistics.h"
#include "host/model/campaign_settings.h"
#include "host/model/model_factory.h"

namespace eglider {

// Samples per chunk (docs/scaling.md): a power of two, so that chunks are whole HDF5 chunks.
inline constexpr long long kDefaultChunkSamples = 1LL << 20;
inline constexpr long long kMinChunkSamples = 1LL << 6;
inline constexpr long long kMaxChunkSamples = 1LL << 22;

// Where a kill test stops the process: with a chunk computed and written but not committed,
// with its data flushed but its count not yet written, and right after the commit.
enum class CommitPoint { kBeforeCommit, kDuringCommit, kAfterCommit };

struct StreamedRunRequest {
  RunRequest run;  // run.samples: the whole campaign's
  std::string output;
  long long chunk_samples = kDefaultChunkSamples;
  bool resume = false;
  int shard_index = 0, shard_count = 1;  // --shard I/N: samples [I N_s / N, (I + 1) N_s / N)
  std::string command_line;
  // Kill tests only: called at each CommitPoint with the index of the chunk in the file.
  std::function<void(CommitPoint, long long chunk)> commit_hook;
};

struct RunProgress {
  std::function<void(long long samples_to_run)> start;  // once, on rank 0
  ProgressCallback update;                              // samples run so far this session
};

struct StreamedRun {
  OutcomeSummary summary;  // of every sample in the file
  RunInfo info;            // runtime_s: this session's
  CampaignField field;     // the sampler the samples ran through, and its data
  long long first_sample = 0, sample_count = 0;
  long long resumed_from = 0;     // samples already committed when this session started
  bool already_complete = false;  // --resume of a finished file: nothing ran
  int ranks = 1;
};

// The samples of shard `index` of `count` of a campaign of `samples`: contiguous, in order, and
// together every sample exactly once; sizes differ by at most one.
SampleRange shard_range(long long samples, int index, int count);

// "I/N" (--shard) -> {I, N}, 0 <= I < N; InputError naming the option otherwise.
std::pair<int, int> parse_shard(const std::string& option, const std::string& text);

// Checks that `request.chunk_samples` is a power of two in range; InputError otherwise.
void require_chunk_samples(const std::string& option, long long chunk_samples);

// InputError, before any sample runs, when request.output is an incomplete results file and
// this is no --resume, or, with --resume, when it holds another run (campaign, seed, sample
// count, shard or eglider version). Rank 0 only (run_streamed_campaign calls it).
void check_output_for_run(const CampaignSettings& settings, const StreamedRunRequest& request);

// Throws InputError for bad input, std::runtime_error for a failure while running; under MPI
// only rank 0's StreamedRun carries the summary.
StreamedRun run_streamed_campaign(const CampaignSettings& settings,
                                  const StreamedRunRequest& request, const RunProgress& progress);

}  // namespace eglider
