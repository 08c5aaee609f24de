#include "host/base/output_paths.h"

#include <filesystem>
#include <system_error>

#include "host/base/errors.h"

namespace eglider {
namespace {

std::filesystem::path normalised(const std::string& path) {
  std::error_code error;
  // weakly_canonical resolves symlinks along the part of the path that exists.
  std::filesystem::path resolved =
      std::filesystem::weakly_canonical(std::filesystem::absolute(path, error), error);
  if (error)
    resolved = std::filesystem::absolute(path, error).lexically_normal();
  return resolved;
}

}  // namespace

bool same_file(const std::string& a, const std::string& b) {
  std::error_code error;
  if (std::filesystem::exists(a, error) && std::filesystem::exists(b, error)) {
    const bool equivalent = std::filesystem::equivalent(a, b, error);
    if (!error)
      return equivalent;
  }
  return normalised(a) == normalised(b);
}

void refuse_output_over_inputs(const std::string& option, const std::string& output,
                               const std::vector<InputFile>& inputs) {
  for (const InputFile& input : inputs) {
    if (!input.path.empty() && same_file(output, input.path)) {
      throw InputError(option + " '" + output + "' is the " + input.role + " '" + input.path +
                       "': an output never replaces an input; choose another path");
    }
  }
}

void require_hdf5_extension(const std::string& option, const std::string& path) {
  const std::string extension = std::filesystem::path(path).extension().string();
  if (extension != ".h5" && extension != ".hdf5") {
    throw InputError(option + " '" + path +
                     "': this output is an HDF5 file; give it the extension .h5 (or .hdf5)");
  }
}

}  // namespace eglider
