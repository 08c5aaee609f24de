#include "host/model/harmonic_coefficients.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "host/base/errors.h"

namespace eglider {
namespace {

// A degree-200 ICGEM file with sigmas is about 2 MB; ten times that is not a coefficient file.
constexpr std::size_t kMaxCoefficientFileBytes = 32u << 20;

}  // namespace

HarmonicCoefficientSet load_harmonic_coefficients(const std::string& path) {
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored))
    throw InputError(
        fmt::format("cannot open gravity coefficient file '{}': it is a directory", path));
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    throw InputError(
        fmt::format("cannot open gravity coefficient file '{}': {}", path, std::strerror(errno)));
  }
  std::string text(kMaxCoefficientFileBytes + 1, '\0');
  file.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(file.gcount()));
  if (text.size() > kMaxCoefficientFileBytes) {
    throw InputError(fmt::format("gravity coefficient file '{}': larger than the limit of {} bytes",
                                 path, kMaxCoefficientFileBytes));
  }
  if (std::filesystem::path(path).extension() == ".gfc")
    return parse_icgem_harmonics(text, path);
  return parse_eglider_harmonics(text, path);
}

}  // namespace eglider
