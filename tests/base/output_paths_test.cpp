// The host floor's guards against bad input: an output is never one of the inputs (by file
// identity, through links and odd spellings), and sizes past the memory limit are refused.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "host/base/errors.h"
#include "host/base/memory_limit.h"
#include "host/base/output_paths.h"
#include "tests/support/temp_dir.h"

namespace eglider {
namespace {

TEST_CASE("same_file sees one file through a symlink, a hard link and a dotted path",
          "[base][paths]") {
  testing::TempDir dir("eglider-paths");
  const std::string campaign = dir.file("a.toml");
  std::ofstream(campaign) << "x = 1\n";
  std::filesystem::create_symlink(campaign, dir.file("link.toml"));
  std::filesystem::create_hard_link(campaign, dir.file("hard.toml"));
  std::ofstream(dir.file("other.toml")) << "x = 1\n";  // same content, another file
  CHECK(same_file(campaign, dir.file("link.toml")));
  CHECK(same_file(campaign, dir.file("hard.toml")));
  CHECK(same_file(campaign, (dir.path / "." / ".." / dir.path.filename() / "a.toml").string()));
  CHECK_FALSE(same_file(campaign, dir.file("other.toml")));
  // Neither exists yet: the normalised absolute paths decide.
  CHECK(same_file(dir.file("new.h5"), (dir.path / "sub" / ".." / "new.h5").string()));
  CHECK_FALSE(same_file(dir.file("new.h5"), dir.file("new.html")));
}

TEST_CASE("An output that is an input is refused, naming both", "[base][paths]") {
  testing::TempDir dir("eglider-paths");
  const std::string campaign = dir.file("a.toml");
  std::ofstream(campaign) << "x = 1\n";
  std::filesystem::create_symlink(campaign, dir.file("link.h5"));
  CHECK_THROWS_MATCHES(
      refuse_output_over_inputs("--out", dir.file("link.h5"), {{"campaign file", campaign}}),
      InputError,
      Catch::Message("--out '" + dir.file("link.h5") + "' is the campaign file '" + campaign +
                     "': an output never replaces an input; choose another path"));
  CHECK_NOTHROW(
      refuse_output_over_inputs("--out", dir.file("results.h5"), {{"campaign file", campaign}}));
}

TEST_CASE("HDF5 outputs need the .h5 extension", "[base][paths]") {
  CHECK_NOTHROW(require_hdf5_extension("--out", "z.h5"));
  CHECK_NOTHROW(require_hdf5_extension("--out", "dir.d/z.hdf5"));
  CHECK_THROWS_AS(require_hdf5_extension("--out", "z.txt"), InputError);
  CHECK_THROWS_AS(require_hdf5_extension("--out", "z"), InputError);
}

TEST_CASE("Memory sizes parse with binary suffixes and refuse the rest", "[base][memory]") {
  CHECK(parse_memory_size("--max-memory", "1024") == 1024);
  CHECK(parse_memory_size("--max-memory", "1K") == 1024);
  CHECK(parse_memory_size("--max-memory", "512m") == 512ull << 20);
  CHECK(parse_memory_size("--max-memory", "8G") == 8ull << 30);
  for (const char* bad : {"", "0", "-1", "1.5G", "G", "lots", "99999999999999999999", "1P"}) {
    INFO(bad);
    CHECK_THROWS_AS(parse_memory_size("--max-memory", bad), InputError);
  }
}

TEST_CASE("require_memory refuses past the limit, naming the input and the bytes",
          "[base][memory]") {
  const std::uint64_t previous = memory_limit_bytes();
  set_memory_limit_bytes(1 << 20);
  CHECK_NOTHROW(require_memory("--samples 10", 1 << 20));
  CHECK_THROWS_MATCHES(require_memory("--samples 10", (1 << 20) + 1), InputError,
                       Catch::Message("--samples 10 needs 1048577 bytes (0.000977 GiB), more "
                                      "than the memory limit of 1048576 bytes (0.000977 GiB; "
                                      "set it with --max-memory)"));
  set_memory_limit_bytes(previous);
}

TEST_CASE("The default memory limit is a positive part of the machine", "[base][memory]") {
  CHECK(memory_limit_bytes() > 0);
}

}  // namespace
}  // namespace eglider
