#include "host/base/output_header.h"

#include "build_info.h"
#include "host/base/atomic_file.h"
#include "host/base/hdf5.h"

namespace eglider {

void write_output_header(hid_t file, const std::string& format, int format_version) {
  h5::write_string_attribute(file, "format", format);
  h5::write_double_attribute(file, "format_version", format_version);
  h5::write_string_attribute(file, "eglider_version", build_info::kVersion);
  h5::write_string_attribute(file, "git_sha", build_info::kGitSha);
  h5::write_string_attribute(file, "created_utc", utc_timestamp());
}

void record_command_line(hid_t file, const std::string& command_line) {
  h5::write_string_attribute(file, "command_line", command_line);
}

}  // namespace eglider
