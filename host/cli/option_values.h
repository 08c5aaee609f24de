#pragma once
// Values given on the command line: the parsing every command shares, so that a number, a list
// or a backend means the same on every command.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "host/model/campaign_settings.h"

namespace eglider {

// The whole text as a finite number; nothing for "", trailing characters, overflow, underflow.
std::optional<double> finite_number(const std::string& text);

// The same rule for the options CLI11 converts to double itself (--at, --body-center, --offset,
// ...): CLI11 would take "nan" and "inf", so each of them carries this check.
CLI::Validator finite_number_check();

// A seed: the whole text as a decimal integer in the full unsigned 64-bit range; InputError
// naming `option` and the range otherwise (a sign, a fraction, 2^64 or more).
unsigned long long parse_seed(const std::string& option, const std::string& text);

// "a,b,,c" -> {"a", "b", "", "c"}: empty parts are kept so the caller can refuse them.
std::vector<std::string> split_list(const std::string& text);

// An HDF5 output named by OPTION: the extension .h5, a writable file (not a directory), and none
// of the campaign's input files. Commands call it before they compute anything.
void check_hdf5_output(const std::string& option, const std::string& path,
                       const CampaignSettings& settings);

// --interpolation on the analysis commands: trilinear-e or tricubic-phi (checked by CLI11).
void add_interpolation_option(CLI::App* command, std::string* value);
// "" (not given): nothing; otherwise the scheme named.
std::optional<FieldInterpolationChoice> interpolation_option(const std::string& name);

// --backend: "" keeps the campaign's choice; otherwise auto, gpu or cpu (checked by CLI11).
BackendChoice backend_option(const std::string& name, BackendChoice campaign_choice);

}  // namespace eglider
