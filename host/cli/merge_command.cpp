#include "host/cli/merge_command.h"

#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "host/base/atomic_file.h"
#include "host/base/output_paths.h"
#include "host/cli/cli.h"
#include "host/cli/outcome_json.h"
#include "host/outputs/results_merge.h"

namespace eglider {

void add_merge_command(CLI::App& app, MergeOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "merge", "Join the shard files of one eglider run --shard I/N into one results file");
  cmd->add_option("shards", o.shards, "The shard results files, in any order")->required();
  cmd->add_option("--out", o.out, "The merged results file")->required();
  cmd->add_flag("--json", o.json, "Print the summary as one JSON object");
}

int run_merge_command(const MergeOptions& o) {
  require_writable(o.out);
  std::vector<InputFile> inputs;
  for (const std::string& shard : o.shards)
    inputs.push_back({"shard file", shard});
  refuse_output_over_inputs("--out", o.out, inputs);
  require_hdf5_extension("--out", o.out);
  const MergedResults merged = merge_results_files(o.shards, o.out, o.command_line);
  const OutcomeSummary& s = merged.summary;
  if (o.json) {
    nlohmann::ordered_json json;
    json["samples"] = s.samples;
    json["shards"] = merged.shards;
    json["outcomes"] = outcome_counts_json(s);
    json["hold_probability"] = s.hold_probability.estimate;
    json["output"] = o.out;
    std::cout << json.dump(2) << '\n';
    return kExitSuccess;
  }
  std::cout << fmt::format("merged    {} shards, {} samples\n", merged.shards, s.samples)
            << fmt::format("hold      P = {:.4f}, 95% Wilson interval [{:.4f}, {:.4f}]\n",
                           s.hold_probability.estimate, s.hold_probability.low,
                           s.hold_probability.high)
            << fmt::format("results   {}\n", o.out);
  return kExitSuccess;
}

}  // namespace eglider
