#pragma once
// Values given on the command line: the parsing every command shares, so that a number, a list
// or a backend means the same on every command.
#include <optional>
#include <string>
#include <vector>

#include "host/model/campaign_settings.h"

namespace eglider {

// The whole text as a finite number; nothing for "", trailing characters, overflow, underflow.
std::optional<double> finite_number(const std::string& text);

// "a,b,,c" -> {"a", "b", "", "c"}: empty parts are kept so the caller can refuse them.
std::vector<std::string> split_list(const std::string& text);

// --backend: "" keeps the campaign's choice; otherwise auto, gpu or cpu (checked by CLI11).
BackendChoice backend_option(const std::string& name, BackendChoice campaign_choice);

}  // namespace eglider
