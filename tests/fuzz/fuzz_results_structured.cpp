// Structure-aware fuzz target of the results file reader the report is drawn from
// (docs/results-format.md): the bytes choose how a valid results file of 5 samples (with
// dispersed parameters and, sometimes, a /comparison group) departs from the format
// (structured_hdf5.h). InputError is the expected refusal; anything else escaping, a crash or a
// sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "host/base/errors.h"
#include "host/outputs/results_file_reader.h"
#include "tests/fuzz/structured_fuzz_setup.h"
#include "tests/fuzz/structured_hdf5.h"

namespace {

const std::vector<std::string> kNames = {"junk",
                                         "format",
                                         "format_version",
                                         "eglider_version",
                                         "git_sha",
                                         "created_utc",
                                         "seed",
                                         "backend",
                                         "device",
                                         "command_line",
                                         "field_synthetic",
                                         "field",
                                         "campaign",
                                         "kind",
                                         "description",
                                         "source_path",
                                         "source_toml",
                                         "resolved_json",
                                         "samples",
                                         "outcome",
                                         "names",
                                         "hold_time",
                                         "min_altitude",
                                         "max_excursion",
                                         "t_final",
                                         "final_position",
                                         "params",
                                         "target",
                                         "units",
                                         "summary",
                                         "hold_probability",
                                         "hold_probability_ci95",
                                         "runtime_s",
                                         "comparison",
                                         "basin",
                                         "texture_mode",
                                         "verdict",
                                         "agree",
                                         "disagree",
                                         "cpu_outcome",
                                         "velocity_difference",
                                         "position_relative_difference",
                                         "eglider-results",
                                         "eglider-field",
                                         "{}",
                                         "[",
                                         "hold,impact",
                                         "hold,,",
                                         ",",
                                         "mass"};

constexpr hsize_t kSamples = 5;

std::vector<double> series(double first) {
  std::vector<double> values(kSamples);
  for (std::size_t i = 0; i < values.size(); ++i)
    values[i] = first + static_cast<double>(i);
  return values;
}

void comparison(eglider::fuzz::StructuredFile& f, hid_t root) {
  const hid_t group = f.group(root, "comparison");
  f.string_attribute(group, "texture_mode", "hardware");
  f.string_attribute(group, "cpu_device", "cpu");
  f.string_attribute(group, "gpu_device", "gpu");
  for (const char* name :
       {"cpu_runtime_s", "gpu_runtime_s", "median_relative_position", "max_relative_position",
        "median_velocity_difference_m_s", "max_velocity_difference_m_s", "outcome_mismatches",
        "tolerance_median_relative_position", "tolerance_outcome_mismatch_fraction"})
    f.number_attribute(group, name, 0.0);
  f.string_attribute(group, "verdict", "agree");
  f.dataset(group, "position_relative_difference", {kSamples}, series(0.0));
  f.dataset(group, "velocity_difference", {kSamples}, series(0.0));
  f.dataset(group, "cpu_outcome", {kSamples}, {0, 1, 0, 2, 0});
}

void build(eglider::fuzz::StructuredFile& f) {
  const hid_t root = f.root();
  f.string_attribute(root, "format", "eglider-results");
  f.number_attribute(root, "format_version", 1.0);
  for (const char* name :
       {"eglider_version", "git_sha", "created_utc", "seed", "backend", "device", "command_line"})
    f.string_attribute(root, name, "1");
  f.number_attribute(root, "field_synthetic", 1.0);
  f.string_attribute(root, "field", "{\"source\": \"synthetic\"}");
  const hid_t campaign = f.group(root, "campaign");
  f.string_attribute(campaign, "kind", "hover");
  f.string_attribute(campaign, "source_toml", "[campaign]\nname = \"fuzz\"\n");
  f.string_attribute(campaign, "resolved_json", "{\"campaign\": {\"name\": \"fuzz\"}}");

  const hid_t samples = f.group(root, "samples");
  const hid_t outcome = f.dataset(samples, "outcome", {kSamples}, {0, 1, 0, 2, 0});
  f.string_attribute(outcome, "names", "hold,impact,escape");
  f.dataset(samples, "hold_time", {kSamples}, series(10.0));
  f.dataset(samples, "min_altitude", {kSamples}, series(100.0));
  f.dataset(samples, "max_excursion", {kSamples}, series(1.0));
  f.dataset(samples, "t_final", {kSamples}, series(10.0));
  f.dataset(samples, "final_position", {kSamples, 3}, std::vector<double>(3 * kSamples, 1.5));
  if (f.pick(2) == 0) {
    const hid_t params = f.group(samples, "params");
    const hid_t mass = f.dataset(params, "mass", {kSamples}, series(5.0));
    f.string_attribute(mass, "target", "spacecraft.mass");
    f.string_attribute(mass, "units", "kg");
    const hid_t position =
        f.dataset(params, "position", {kSamples, 3}, std::vector<double>(3 * kSamples, 2.0));
    f.string_attribute(position, "target", "initial.position");
    f.junk(params);
  }
  const hid_t summary = f.group(root, "summary");
  f.number_attribute(summary, "hold_probability", 0.6);
  f.numbers_attribute(summary, "hold_probability_ci95", {0.2, 0.9});
  f.number_attribute(summary, "runtime_s", 0.1);
  f.number_attribute(summary, "samples", static_cast<double>(kSamples));
  if (f.pick(2) == 1)
    comparison(f, root);
  f.junk(root);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static eglider::fuzz::InputFile& input = eglider::fuzz::structured_input("results.h5");
  eglider::fuzz::StructuredFile file(data, size, kNames);
  build(file);
  const std::string path = file.write(input);
  if (path.empty())
    return 0;
  try {
    (void)eglider::read_campaign_results(path);
  } catch (const eglider::InputError&) {
    // expected rejection
  }
  return 0;
}
