#pragma once
// The command that made an output, recorded as the root attribute `command_line` of results
// files so a report can say exactly how to rerun it.
#include <string>
#include <string_view>

#include "host/io/hdf5.h"

namespace eglider {

// POSIX shell quoting: words of safe characters stay bare, anything else is single-quoted
// ('it'\''s'), so the text pastes back into a shell as the same words.
std::string shell_quote(std::string_view word);

// argv[0..argc) as one shell-quoted line.
std::string quoted_command_line(int argc, char** argv);

// Opens a file just written (still at its .partial path) to add to it; std::runtime_error when
// it cannot be opened for writing.
h5::Handle open_hdf5_for_update(const std::string& path);

// The root attribute `command_line`.
void record_command_line(hid_t file, const std::string& command_line);

}  // namespace eglider
