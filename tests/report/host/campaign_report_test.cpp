// The report of a small campaign run in the test: every section, the SYNTHETIC banner exactly
// when the field is synthetic, no scripts, well-formed markup, and report.json carrying the
// results file's numbers. Also the command-line contract of eglider report and run --no-report.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/report/report_page.h"
#include "host/base/errors.h"
#include "host/base/hdf5.h"
#include "host/base/output_header.h"
#include "host/base/shell_quote.h"
#include "host/cli/cli.h"
#include "host/engine/campaign_runner.h"
#include "host/model/campaign_loader.h"
#include "host/outputs/comparison_group.h"
#include "host/outputs/results_file.h"
#include "host/outputs/results_file_reader.h"
#include "tests/report/xml_check.h"
#include "tests/support/campaign_fixture.h"
#include "tests/support/temp_dir.h"

namespace eglider {
namespace {

// Free drift about a hold sphere of 1 m with 1 mm/s velocity errors for 1000 s: about 20 % of
// the samples stay (a chi-3 law, tests/engine/free_drift_campaign_test.cpp), the others leave at
// R / |v|, so the survival curve falls through 0.5 and has a median. Two dispersed targets give
// the drivers section four components to rank.
testing::CampaignToml free_drift() {
  return testing::CampaignToml::minimal()
      .set("campaign",
           {{"name", "report-test <&>"},
            {"description", "Free drift for the report test: <b>not bold</b> & \"quoted\""},
            {"seed", 11},
            {"backend", "cpu"}})
      .set("body", {{"mu", 1e-20}, {"radius", 1.0}})
      .set("orbit", "period_days", 1e12)
      .replace_section("spacecraft",
                       {{"mass", 1.0}, {"radius", 0.1}, {"srp", "none"}, {"charge_to_mass", 1e-6}})
      .set("initial", "position", {1000.0, 0.0, 0.0})
      .set("propagation",
           {{"integrator", "rk4"}, {"step", 50.0}, {"duration", 1000.0}, {"escape_distance", 1e6}})
      .set("hold", {{"center", {1000.0, 0.0, 0.0}}, {"radius", 1.0}})
      .add_dispersion("initial.velocity", "normal", {{"sigma", 1e-3}})
      .add_dispersion("spacecraft.charge_to_mass", "uniform", {{"low", 0.5e-6}, {"high", 1.5e-6}});
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Runs the campaign on the CPU and writes its results file, as eglider run does.
CampaignRun run_to_file(const std::string& toml, long long samples, const std::string& path) {
  const CampaignSettings settings = parse_campaign_toml(toml, "report-test.toml");
  RunRequest request;
  request.backend = BackendChoice::kCpu;
  request.samples = samples;
  request.seed = settings.campaign.seed;
  CampaignRun run = run_campaign(settings, request, nullptr);
  write_results_file(path, settings, run.field.data.get(), run.outputs, run.summary, run.info);
  record_command_line(h5::open_file_update(path), "eglider run 'report test.toml'");
  return run;
}

// Adds a /comparison group as eglider compare --out does, with made-up differences.
void add_comparison(const std::string& path, const CampaignRun& run) {
  ComparisonRecord record;
  record.texture_mode = "precise";
  record.cpu_device = "CPU, test";
  record.gpu_device = "GPU <test>";
  const std::size_t n = run.outputs.results.size();
  for (std::size_t i = 0; i < n; ++i) {
    record.position_relative_difference.push_back(i % 10 == 0 ? 0.0 : 1e-9 * (1.0 + i));
    record.velocity_difference_m_s.push_back(1e-12);
    // One sample's outcome differs: the CPU called it impact.
    record.cpu_outcome.push_back(i == 3 ? 2 : static_cast<int>(run.outputs.results[i].outcome));
  }
  record.median_relative_position = 2.5e-7;
  record.max_relative_position = 5e-7;
  record.outcome_mismatches = 1;
  record.tolerance_median_relative_position = 1e-6;
  record.tolerance_outcome_mismatch_fraction = 0.005;
  record.agree = true;
  write_comparison_group(h5::open_file_update(path), record);
}

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

void check_page_is_clean(const std::string& html) {
  CHECK(lower(html).find("<script") == std::string::npos);
  CHECK(lower(html).find("javascript:") == std::string::npos);
  CHECK(html.find("src=\"http") == std::string::npos);
  CHECK(html.find("href=\"http") == std::string::npos);
  CHECK(html.find("@import") == std::string::npos);
  CHECK(html.find("@media print") != std::string::npos);
  // Strings from the file are escaped: the campaign's name and description carry < & ".
  CHECK(html.find("report-test &lt;&amp;&gt;") != std::string::npos);
  CHECK(html.find("<b>not bold</b>") == std::string::npos);
  // Well-formed: the page is written as polyglot markup, so it parses as XML too.
  const std::string body = html.substr(html.find("<html"));
  CHECK(testing::tag_balance_errors(body) == "");
  if (testing::have_xmllint())
    CHECK(testing::xmllint_errors(html) == "");
}

TEST_CASE("The report of a small campaign has every section and matches the results", "[report]") {
  testing::TempDir dir("eglider-report");
  const std::string results = dir.file("drift.h5");
  const CampaignRun run = run_to_file(free_drift().str(), 500, results);
  add_comparison(results, run);

  const WrittenReport report = write_report(results, {});
  CHECK(report.html_path == dir.file("drift.html"));
  CHECK(report.json_path == dir.file("drift.json"));
  const std::string html = read_text(report.html_path);
  for (const char* id : {"summary", "outcomes", "survival", "distributions", "drivers",
                         "comparison", "reproducibility"}) {
    INFO("section " << id);
    CHECK(html.find(std::string("<section id=\"") + id + "\">") != std::string::npos);
    CHECK(html.find(std::string("<a href=\"#") + id + "\">") != std::string::npos);
  }
  CHECK(html.find("id=\"synthetic-banner\"") == std::string::npos);
  CHECK(html.find("SYNTHETIC FIELD") == std::string::npos);
  check_page_is_clean(html);
  // Every figure has a caption.
  const auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = html.find(what); at != std::string::npos; at = html.find(what, at + 1))
      ++n;
    return n;
  };
  CHECK(count("<figure>") >= 8);
  CHECK(count("<figure>") == count("<figcaption>"));
  CHECK(count("<svg ") == count("<figure>"));
  // The recorded command line is shown, escaped.
  CHECK(html.find("eglider run &apos;report test.toml&apos;") != std::string::npos);

  const nlohmann::json json = nlohmann::json::parse(read_text(report.json_path));
  h5::Handle file = h5::open_file_read(results);
  h5::Handle summary = h5::open_group(file, "summary");
  const double hold_probability = h5::read_double_attribute(summary, "hold_probability");
  CHECK(json["outcomes"]["hold_probability"].get<double>() == hold_probability);
  CHECK(hold_probability == run.summary.hold_probability.estimate);
  CHECK(json["field_synthetic"] == false);
  CHECK(json["sections"].size() == 7);
  // Every sample that is not held lost the hold in free drift, so the Kaplan-Meier curve at the
  // duration equals the held fraction and the events are the lost_hold count.
  const long long held = run.summary.counts[static_cast<int>(SampleOutcome::kHeld)];
  CHECK(json["survival"]["events"] == 500 - held);
  CHECK(json["survival"]["survival_at_duration"].get<double>() ==
        Approx(static_cast<double>(held) / 500).epsilon(1e-12));
  CHECK(json["survival"]["median_hold_time_s"].is_number());
  CHECK(json["outcomes"]["counts"]["held"] == held);
  CHECK(json["drivers"]["parameters"].size() == 4);  // velocity x, y, z and Q/M
  CHECK(json["comparison"]["outcome_mismatches"] == 1);
  CHECK(json["comparison"]["outcome_changes"][0]["cpu"] == "impact");
  CHECK(json["reproducibility"]["command_line"] == "eglider run 'report test.toml'");
  CHECK(json["summary"]["samples"] == 500);
}

// A /comparison group whose codes or count are not whole numbers: converting NaN or 1e300 to an
// integer was undefined behaviour (found by fuzz_results_structured).
TEST_CASE("A /comparison group with non-integer codes is refused", "[report][non-finite]") {
  testing::TempDir dir("eglider-report");
  const std::string results = dir.file("drift.h5");
  const CampaignRun run = run_to_file(free_drift().str(), 20, results);
  add_comparison(results, run);
  {
    const h5::Handle file = h5::open_file_update(results);
    const h5::Handle codes = h5::open_dataset(file, "/comparison/cpu_outcome");
    std::vector<double> values = h5::read_double_dataset(codes);
    values.at(4) = std::numeric_limits<double>::quiet_NaN();
    REQUIRE(H5Dwrite(codes, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0);
  }
  CHECK_THROWS_WITH(read_campaign_results(results),
                    Catch::Contains("drift.h5") && Catch::Contains("/comparison/cpu_outcome") &&
                        Catch::Contains("not a whole number"));
  {
    const h5::Handle file = h5::open_file_update(results);
    const h5::Handle group = h5::open_group(file, "/comparison");
    REQUIRE(H5Adelete(group, "outcome_mismatches") >= 0);
    h5::write_double_attribute(group, "outcome_mismatches", 1e300);
  }
  CHECK_THROWS_WITH(
      read_campaign_results(results),
      Catch::Contains("/comparison/outcome_mismatches") && Catch::Contains("not a whole number"));
}

TEST_CASE("The SYNTHETIC banner appears when the field is synthetic", "[report]") {
  testing::TempDir dir("eglider-report");
  const std::string results = dir.file("uniform.h5");
  run_to_file(
      free_drift().set("field", {{"source", "uniform"}, {"uniform", {0.0, 0.0, 0.0}}}).str(), 200,
      results);
  const WrittenReport report = write_report(results, {}, dir.file("page.html"));
  CHECK(report.json_path == dir.file("page.json"));
  const std::string html = read_text(report.html_path);
  const std::size_t banner = html.find("id=\"synthetic-banner\"");
  REQUIRE(banner != std::string::npos);
  CHECK(banner < html.find("<nav"));  // at the top, before the contents
  CHECK(html.find("SYNTHETIC FIELD") != std::string::npos);
  CHECK(html.find("<section id=\"comparison\">") == std::string::npos);  // no /comparison
  check_page_is_clean(html);
  const nlohmann::json json = nlohmann::json::parse(read_text(report.json_path));
  CHECK(json["field_synthetic"] == true);
}

TEST_CASE("eglider report refuses files that are not results and writes nothing", "[report]") {
  testing::TempDir dir("eglider-report");
  const std::string other = dir.file("other.h5");
  h5::create_file(other);  // an HDF5 file with no eglider header
  const std::string html = dir.file("other.html");
  const auto report_exit = [&](const std::string& input) {
    std::vector<std::string> words{"eglider", "report", input, "--out", html};
    std::vector<char*> argv;
    for (std::string& w : words)
      argv.push_back(w.data());
    return run_cli(static_cast<int>(argv.size()), argv.data());
  };
  CHECK(report_exit(other) == kExitBadInput);
  CHECK_THROWS_WITH(write_report(other, {}),
                    Catch::Contains("other.h5") && Catch::Contains("format attribute"));
  CHECK(report_exit(dir.file("missing.h5")) == kExitBadInput);
  std::ofstream(dir.file("text.h5")) << "not HDF5";
  CHECK(report_exit(dir.file("text.h5")) == kExitBadInput);
  CHECK_FALSE(std::filesystem::exists(html));
  CHECK_FALSE(std::filesystem::exists(dir.file("other.json")));
  CHECK_FALSE(std::filesystem::exists(html + ".partial"));
}

TEST_CASE("eglider run writes the report beside the results unless --no-report", "[report]") {
  testing::TempDir dir("eglider-report");
  const std::string campaign = dir.file("drift.toml");
  free_drift().write_to(campaign);
  const auto run_exit = [&](const std::string& out, bool report) {
    std::vector<std::string> words{"eglider", "run",     campaign, "--samples",
                                   "50",      "--quiet", "--out",  out};
    if (!report)
      words.push_back("--no-report");
    std::vector<char*> argv;
    for (std::string& w : words)
      argv.push_back(w.data());
    return run_cli(static_cast<int>(argv.size()), argv.data());
  };
  CHECK(run_exit(dir.file("quiet.h5"), false) == kExitSuccess);
  CHECK(std::filesystem::exists(dir.file("quiet.h5")));
  CHECK_FALSE(std::filesystem::exists(dir.file("quiet.html")));
  CHECK_FALSE(std::filesystem::exists(dir.file("quiet.json")));

  CHECK(run_exit(dir.file("full.h5"), true) == kExitSuccess);
  CHECK(std::filesystem::exists(dir.file("full.html")));
  const nlohmann::json json = nlohmann::json::parse(read_text(dir.file("full.json")));
  // The command line is recorded from argv, shell-quoted.
  CHECK(json["reproducibility"]["command_line"].get<std::string>().find(
            "eglider run " + shell_quote(campaign) + " --samples 50") == 0);
}

TEST_CASE("shell_quote leaves safe words bare and quotes the rest", "[report]") {
  CHECK(shell_quote("campaigns/default.toml") == "campaigns/default.toml");
  CHECK(shell_quote("--samples=10") == "--samples=10");
  CHECK(shell_quote("my file.toml") == "'my file.toml'");
  CHECK(shell_quote("it's") == "'it'\\''s'");
  CHECK(shell_quote("") == "''");
  CHECK(shell_quote("$HOME;rm") == "'$HOME;rm'");
}

}  // namespace
}  // namespace eglider
