#pragma once
// The eglider command line: subcommands over the library. Exit codes: 0 success, 2 bad input
// (arguments, campaign or field files), 1 runtime failure.
namespace eglider {

constexpr int kExitSuccess = 0;
constexpr int kExitRuntimeFailure = 1;
constexpr int kExitBadInput = 2;

int run_cli(int argc, char** argv);

}  // namespace eglider
