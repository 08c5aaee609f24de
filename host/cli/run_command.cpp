#include "host/cli/run_command.h"

#include <iostream>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "analysis/basin_map.h"
#include "analysis/report/report_page.h"
#include "host/base/atomic_file.h"
#include "host/base/errors.h"
#include "host/base/hdf5.h"
#include "host/base/memory_limit.h"
#include "host/base/output_header.h"
#include "host/base/output_paths.h"
#include "host/base/shell_quote.h"
#include "host/cli/cli.h"
#include "host/cli/option_values.h"
#include "host/cli/progress_reporter.h"
#include "host/engine/campaign_runner.h"
#include "host/model/campaign_choices.h"
#include "host/model/campaign_loader.h"
#include "host/model/field_description.h"
#include "host/outputs/basin_group.h"
#include "host/outputs/results_file.h"

namespace eglider {
namespace {

nlohmann::ordered_json summary_json(const CampaignRun& run, const std::string& output) {
  nlohmann::ordered_json outcomes;
  for (int k = 0; k < kSampleOutcomeCount; ++k)
    outcomes[sample_outcome_name(static_cast<SampleOutcome>(k))] = run.summary.counts[k];
  nlohmann::ordered_json json;
  json["samples"] = run.summary.samples;
  json["backend"] = run.info.backend;
  json["device"] = run.info.device;
  json["outcomes"] = outcomes;
  json["hold_probability"] = run.summary.hold_probability.estimate;
  json["hold_probability_ci95"] = {run.summary.hold_probability.low,
                                   run.summary.hold_probability.high};
  json["runtime_s"] = run.info.runtime_s;
  json["samples_per_s"] = run.summary.samples / std::max(run.info.runtime_s, 1e-9);
  json["seed"] = run.info.seed;
  json["output"] = output;
  return json;
}

nlohmann::ordered_json basin_json(const BasinMap& basin) {
  nlohmann::ordered_json classes;
  for (int k = 0; k < kBasinClassCount; ++k)
    classes[basin_class_name(static_cast<BasinClass>(k))] = basin.counts[k];
  nlohmann::ordered_json others = nlohmann::ordered_json::array();
  for (const Equilibrium& e : basin.equilibria) {
    others.push_back({{"position", {e.position_m.x, e.position_m.y, e.position_m.z}},
                      {"class", stability_class_name(e.stability.stability)}});
  }
  return {{"columns", basin.grid.columns},
          {"rows", basin.grid.rows},
          {"classes", classes},
          {"other_equilibria", others}};
}

// The report beside the results (.html, .json) against the campaign and field file, and against
// the results it is made from.
void refuse_report_over_inputs(const CampaignSettings& settings, const std::string& output,
                               bool with_report) {
  if (!with_report)
    return;
  std::vector<InputFile> inputs = campaign_input_files(settings);
  inputs.push_back({"results file", output});
  const std::string html = default_report_path(output);
  refuse_output_over_inputs("the report of --out", html, inputs);
  refuse_output_over_inputs("the report of --out", report_json_path(html), inputs);
}

}  // namespace

void add_run_command(CLI::App& app, RunOptions& o) {
  CLI::App* cmd = app.add_subcommand("run", "Run a Monte Carlo dispersion campaign");
  cmd->add_option("campaign", o.campaign_path,
                  "Campaign file (TOML); none: the built-in default campaign");
  cmd->add_option("--backend", o.backend, "auto (GPU when present), gpu or cpu")
      ->check(CLI::IsMember(choice_list_strings(kBackendChoices)));
  cmd->add_option("--samples", o.samples, "Number of samples (default: the campaign's)")
      ->check(CLI::Range(1LL, 10'000'000'000LL));
  cmd->add_option("--seed", o.seed,
                  "Random seed, 0 to 18446744073709551615 (default: the campaign's)");
  cmd->add_option("--out", o.out, "Results file (default: <campaign name>-results.h5)");
  cmd->add_option("--threads", o.threads, "CPU threads (default: all cores)")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--texture", o.texture, "GPU field sampling: precise or hardware-linear")
      ->check(CLI::IsMember(choice_list_strings(kTextureModeChoices)));
  cmd->add_option("--trajectories", o.trajectories,
                  "Store decimated trajectories of the first K samples")
      ->check(CLI::Range(0LL, 100000LL));
  cmd->add_option("--trajectory-every", o.trajectory_every,
                  "With --trajectories: keep every k-th accepted step (default 10)")
      ->check(CLI::Range(1LL, 1000000000LL));
  cmd->add_flag("--json", o.json, "Print the summary as one JSON object");
  cmd->add_flag("--quiet", o.quiet, "No progress output");
  cmd->add_flag("--no-report", o.no_report,
                "Do not write the HTML report (and .json) beside the results file");
}

int run_run_command(const RunOptions& o) {
  CampaignSettings settings = load_campaign_or_default(o.campaign_path);
  RunRequest request;
  request.backend = backend_option(o.backend, settings.campaign.backend);
  if (settings.basin && o.samples > 0) {
    throw InputError(
        "--samples: not used with a basin campaign (one sample per pixel of basin.resolution)");
  }
  request.samples = o.samples > 0 ? o.samples : settings.campaign.samples;
  request.seed = o.seed.empty() ? settings.campaign.seed : parse_seed("--seed", o.seed);
  request.threads = o.threads;
  request.texture_mode =
      find_choice(kTextureModeChoices, o.texture).value_or(TextureMode::kPrecise);
  request.trajectory_samples = o.trajectories;
  request.trajectory_every = o.trajectory_every;
  settings.campaign.samples = request.samples;
  settings.campaign.seed = request.seed;
  const std::string output = o.out.empty() ? settings.campaign.name + "-results.h5" : o.out;

  check_hdf5_output("--out", output, settings);
  require_memory(fmt::format("--samples {}", request.samples),
                 campaign_run_host_bytes(request.samples));
  refuse_report_over_inputs(settings, output, !o.no_report);
  ProgressReporter reporter(request.samples, o.quiet || o.json);
  const CampaignRun run =
      run_campaign(settings, request, [&](long long done) { reporter.update(done); });
  reporter.finish();
  const std::optional<BasinMap> basin =
      settings.basin ? std::optional<BasinMap>(make_basin_map(settings, run.field, run.outputs))
                     : std::nullopt;
  write_via_partial(output, [&](const std::string& partial) {
    const h5::Handle file =
        create_results_file(partial, settings, run.field.data.get(), run.outputs, run.summary,
                            run.info, run.trajectories);
    record_command_line(file, o.command_line);
    if (basin)
      write_basin_group(file, *basin);
  });
  // The results are in place before the report starts: a report failure loses nothing.
  std::optional<std::string> report;
  bool report_failed = false;
  if (!o.no_report) {
    try {
      report = write_report(output, {}).html_path;
    } catch (const std::exception& e) {
      std::cerr << "eglider: error: report not written (results kept in " << output
                << "): " << e.what() << '\n';
      report_failed = true;
    }
  }
  const int exit_code = report_failed ? kExitRuntimeFailure : kExitSuccess;

  if (o.json) {
    nlohmann::ordered_json json = summary_json(run, output);
    json["report"] = report ? nlohmann::ordered_json(*report) : nlohmann::ordered_json(nullptr);
    if (basin)
      json["basin"] = basin_json(*basin);
    std::cout << json.dump(2) << '\n';
    return exit_code;
  }
  const auto& p = run.summary.hold_probability;
  std::cout << fmt::format("campaign  {} ({})\n", settings.campaign.name, settings.source_path)
            << fmt::format("field     {}\n",
                           field_summary_line(settings.field, run.field.data.get()))
            << fmt::format("backend   {} on {}\n", run.info.backend, run.info.device)
            << fmt::format("samples   {} (seed {})\n", run.summary.samples, run.info.seed);
  for (int k = 0; k < kSampleOutcomeCount; ++k) {
    std::cout << fmt::format("  {:<19}{}\n", sample_outcome_name(static_cast<SampleOutcome>(k)),
                             run.summary.counts[k]);
  }
  std::cout << fmt::format("hold      P = {:.4f}, 95% Wilson interval [{:.4f}, {:.4f}]\n",
                           p.estimate, p.low, p.high)
            << fmt::format("runtime   {:.3f} s, {:.4g} samples/s\n", run.info.runtime_s,
                           run.summary.samples / std::max(run.info.runtime_s, 1e-9))
            << fmt::format("results   {}\n", output);
  if (report)
    std::cout << fmt::format("report    {}\n", *report);
  if (basin) {
    std::cout << fmt::format("basin     {} x {} pixels, {} other equilibria\n", basin->grid.columns,
                             basin->grid.rows, basin->equilibria.size());
    for (int k = 0; k < kBasinClassCount; ++k) {
      std::cout << fmt::format("  {:<19}{}\n", basin_class_name(static_cast<BasinClass>(k)),
                               basin->counts[k]);
    }
  }
  return exit_code;
}

}  // namespace eglider
