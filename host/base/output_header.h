#pragma once
// The root attributes that make every eglider HDF5 output self-describing: its format and
// version, the eglider version and git sha that wrote it, and when.
#include <hdf5.h>

#include <string>

namespace eglider {

void write_output_header(hid_t file, const std::string& format, int format_version);

// The root attribute `command_line`: the command that made the output, so a report can say
// exactly how to rerun it.
void record_command_line(hid_t file, const std::string& command_line);

}  // namespace eglider
