#include "host/base/memory_limit.h"

#include <fstream>
#include <string>

#include <unistd.h>

#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "host/base/errors.h"

namespace eglider {
namespace {

std::optional<std::uint64_t>& chosen_limit() {
  static std::optional<std::uint64_t> limit;
  return limit;
}

std::uint64_t half_physical_memory() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page_size = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page_size <= 0)
    return std::uint64_t{4} << 30;  // unknown: a modest 4 GiB
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page_size) / 2;
}

double gib(double bytes) {
  return bytes / static_cast<double>(1ull << 30);
}

}  // namespace

std::uint64_t memory_limit_bytes() {
  return chosen_limit() ? *chosen_limit() : half_physical_memory();
}

void set_memory_limit_bytes(std::uint64_t bytes) {
  chosen_limit() = bytes;
}

std::uint64_t parse_memory_size(const std::string& option, const std::string& text) {
  std::string digits = text;
  int shift = 0;
  if (!digits.empty()) {
    const char unit = digits.back();
    const std::string units = "KMGT";
    const std::size_t power = units.find(static_cast<char>(unit & ~0x20));  // either case
    if (power != std::string::npos) {
      shift = 10 * static_cast<int>(power + 1);
      digits.pop_back();
    }
  }
  const bool whole = !digits.empty() && digits.size() <= 15 &&
                     digits.find_first_not_of("0123456789") == std::string::npos;
  const std::uint64_t value = whole ? std::stoull(digits) : 0;
  if (!whole || value == 0 || (shift > 0 && value > (std::uint64_t{1} << (63 - shift)))) {
    throw InputError(option +
                     ": expected a size in bytes > 0, optionally with K, M, G or T "
                     "(e.g. 512M, 8G) (got '" +
                     text + "')");
  }
  return value << shift;
}

void require_memory(const std::string& what, double bytes) {
  const std::uint64_t limit = memory_limit_bytes();
  if (!(bytes > static_cast<double>(limit)))
    return;
  throw InputError(fmt::format(
      "{} needs {:.0f} bytes ({:.3g} GiB), more than the memory limit of {} bytes ({:.3g} GiB; "
      "set it with --max-memory)",
      what, bytes, gib(bytes), limit, gib(static_cast<double>(limit))));
}

std::uint64_t peak_resident_bytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmHWM:", 0) == 0)
      return std::stoull(line.substr(6)) * 1024;  // "VmHWM:   123456 kB"
  }
  return 0;
}

}  // namespace eglider
