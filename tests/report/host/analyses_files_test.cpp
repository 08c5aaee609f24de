// Which files the report takes as analyses: each is recognised by its root `format` attribute,
// and anything else is refused with one message naming the file (exit 2 from eglider report).
#include <catch2/catch.hpp>

#include <fstream>
#include <string>

#include "analysis/report/report_analyses.h"
#include "host/base/errors.h"
#include "host/base/hdf5.h"
#include "host/base/output_header.h"
#include "tests/support/temp_dir.h"

namespace eglider {
namespace {

// An HDF5 file with the output header of `format` and nothing else.
std::string header_only_file(const testing::TempDir& dir, const std::string& name,
                             const std::string& format) {
  const std::string path = dir.file(name);
  h5::Handle file = h5::create_file(path);
  write_output_header(file, format, 1);
  return path;
}

std::string refusal(const std::vector<std::string>& analyses, const std::string& results) {
  try {
    analysis_sections(analyses, results);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST_CASE("An unknown analysis format is refused, naming the file", "[report]") {
  testing::TempDir dir("eglider-analysis-files");
  const std::string path = header_only_file(dir, "other.h5", "eglider-something");
  const std::string message = refusal({path}, "");
  CHECK(contains(message, path));
  CHECK(contains(message, "eglider-something"));
  CHECK(contains(message, "eglider-zvc"));
}

TEST_CASE("A file that is not HDF5 or has no format is refused, naming it", "[report]") {
  testing::TempDir dir("eglider-analysis-files");
  const std::string text = dir.file("notes.h5");
  std::ofstream(text) << "not HDF5\n";
  CHECK(contains(refusal({text}, ""), text));
  const std::string bare = dir.file("bare.h5");
  h5::create_file(bare);
  const std::string message = refusal({bare}, "");
  CHECK(contains(message, bare));
  CHECK(contains(message, "format"));
  CHECK(contains(refusal({dir.file("missing.h5")}, ""), "missing.h5"));
}

TEST_CASE("Campaign results without a basin are refused as an analysis", "[report]") {
  testing::TempDir dir("eglider-analysis-files");
  const std::string path = header_only_file(dir, "results.h5", "eglider-results");
  const std::string message = refusal({path}, "");
  CHECK(contains(message, path));
  CHECK(contains(message, "/basin"));
  // As the report's own results file it simply has no basin section.
  CHECK(analysis_sections({}, path).empty());
}

TEST_CASE("A known format with a broken layout is refused, naming the file", "[report]") {
  testing::TempDir dir("eglider-analysis-files");
  for (const char* format : {"eglider-zvc", "eglider-equilibria", "eglider-hover"}) {
    const std::string path = header_only_file(dir, std::string(format) + ".h5", format);
    const std::string message = refusal({path}, "");
    CHECK(contains(message, path));
    CHECK(contains(message, "missing"));
  }
}

TEST_CASE("No analysis files and no basin give no analysis sections", "[report]") {
  CHECK(analysis_sections({}, "").empty());
}

}  // namespace
}  // namespace eglider
