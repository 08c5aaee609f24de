#pragma once
// POSIX shell quoting, so a recorded command line pastes back into a shell as the same words.
#include <string>
#include <string_view>

namespace eglider {

// Words of safe characters stay bare, anything else is single-quoted ('it'\''s').
std::string shell_quote(std::string_view word);

// argv[0..argc) as one shell-quoted line.
std::string quoted_command_line(int argc, char** argv);

}  // namespace eglider
