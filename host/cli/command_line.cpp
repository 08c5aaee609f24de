#include "host/cli/command_line.h"

#include <stdexcept>

namespace eglider {

std::string shell_quote(std::string_view word) {
  const auto safe = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           std::string_view("_@%+=:,./-").find(c) != std::string_view::npos;
  };
  bool bare = !word.empty();
  for (char c : word)
    bare = bare && safe(c);
  if (bare)
    return std::string(word);
  std::string quoted = "'";
  for (char c : word)
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string quoted_command_line(int argc, char** argv) {
  std::string line;
  for (int i = 0; i < argc; ++i)
    line += (i ? " " : "") + shell_quote(argv[i]);
  return line;
}

h5::Handle open_hdf5_for_update(const std::string& path) {
  h5::silence_library_errors();
  h5::Handle file(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose);
  if (!file.valid())
    throw std::runtime_error("cannot reopen '" + path + "' for writing");
  return file;
}

void record_command_line(hid_t file, const std::string& command_line) {
  h5::write_string_attribute(file, "command_line", command_line);
}

}  // namespace eglider
