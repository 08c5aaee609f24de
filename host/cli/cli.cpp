#include "host/cli/cli.h"

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <optional>
#include <string_view>
#include <vector>

#include "build_info.h"
#include "host/base/did_you_mean.h"
#include "host/base/errors.h"
#include "host/base/memory_limit.h"
#include "host/base/shell_quote.h"
#include "host/campaign/ranks.h"
#include "host/cli/body_command.h"
#include "host/cli/compare_command.h"
#include "host/cli/equilibria_command.h"
#include "host/cli/field_command.h"
#include "host/cli/hover_command.h"
#include "host/cli/merge_command.h"
#include "host/cli/propagate_command.h"
#include "host/cli/report_command.h"
#include "host/cli/run_command.h"
#include "host/cli/validate_command.h"
#include "host/cli/zvc_command.h"

namespace eglider {
namespace {

// CLI11 would only say that an argument was not expected; the user typed a command name, so
// the message names it and lists the commands there are.
std::optional<std::string> unknown_command_message(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-' || argv[1][0] == '\0')
    return std::nullopt;
  const std::string typed = argv[1];
  std::vector<std::string_view> names;
  std::string list;
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (command->get_name() == typed)
      return std::nullopt;
    names.push_back(command->get_name());
    list += (list.empty() ? "" : ", ") + command->get_name();
  }
  const std::string suggestion = suggest_name(typed, names, "commands");
  const bool close = suggestion.rfind("did you mean", 0) == 0;
  return "unknown command '" + typed + "'; " + (close ? suggestion + "; " : "") +
         "valid commands: " + list;
}

}  // namespace

int run_cli(int argc, char** argv) {
  CLI::App app{
      "eglider: Monte Carlo dispersion analysis of electrostatically actuated spacecraft "
      "(E-Glider) hovering near small asteroids"};
  app.set_version_flag("--version", std::string("eglider ") + build_info::kVersion + " (git " +
                                        build_info::kGitSha + ")");
  app.require_subcommand(1);
  // Accepted before or after the command's name (fallthrough): eglider run --max-memory 8G ...
  std::string max_memory;
  app.add_option("--max-memory", max_memory,
                 "Refuse inputs that need more memory than this, bytes with K, M, G or T "
                 "(default: half the physical memory)");
  app.fallthrough();
  PropagateOptions propagate;
  add_propagate_command(app, propagate);
  ValidateOptions validate;
  add_validate_command(app, validate);
  FieldOptions field;
  add_field_command(app, field);
  RunOptions run;
  add_run_command(app, run);
  CompareOptions compare;
  add_compare_command(app, compare);
  EquilibriaOptions equilibria;
  add_equilibria_command(app, equilibria);
  HoverOptions hover;
  add_hover_command(app, hover);
  ZvcOptions zvc;
  add_zvc_command(app, zvc);
  ReportOptions report;
  add_report_command(app, report);
  MergeOptions merge;
  add_merge_command(app, merge);
  BodyOptions body;
  add_body_command(app, body);
  // Results files record how they were made, so a report can show the command to rerun.
  run.command_line = compare.command_line = merge.command_line = quoted_command_line(argc, argv);
  if (const auto message = unknown_command_message(app, argc, argv)) {
    std::cerr << "eglider: error: " << *message << '\n';
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 uses its own codes (105, 106...); eglider promises 0 for help/version, 2 for misuse.
    const int code = app.exit(e);
    return code == 0 ? kExitSuccess : kExitBadInput;
  }
  try {
    if (!max_memory.empty())
      set_memory_limit_bytes(parse_memory_size("--max-memory", max_memory));
    if (app.got_subcommand("propagate"))
      return run_propagate_command(propagate);
    if (app.got_subcommand("validate"))
      return run_validate_command(validate);
    if (app.got_subcommand("field"))
      return run_field_command(app, field);
    if (app.got_subcommand("run"))
      return run_run_command(run);
    if (app.got_subcommand("compare"))
      return run_compare_command(compare);
    if (app.got_subcommand("equilibria"))
      return run_equilibria_command(equilibria);
    if (app.got_subcommand("hover"))
      return run_hover_command(hover);
    if (app.got_subcommand("zvc"))
      return run_zvc_command(zvc);
    if (app.got_subcommand("report"))
      return run_report_command(report);
    if (app.got_subcommand("merge"))
      return run_merge_command(merge);
    if (app.got_subcommand("body"))
      return run_body_command(app, body);
  } catch (const InputError& e) {
    // Under mpirun every rank fails alike (Ranks::on_root); rank 0 alone says why.
    if (launched_rank() == 0)
      std::cerr << "eglider: error: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    if (launched_rank() == 0)
      std::cerr << "eglider: runtime failure: " << e.what() << '\n';
    return kExitRuntimeFailure;
  }
  return kExitBadInput;
}

}  // namespace eglider
