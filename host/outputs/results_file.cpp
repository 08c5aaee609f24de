#include "host/outputs/results_file.h"

#include <fstream>
#include <sstream>

#include "host/base/atomic_file.h"
#include "host/base/errors.h"
#include "host/base/hdf5.h"
#include "host/base/output_header.h"
#include "host/model/campaign_choices.h"
#include "host/model/campaign_loader.h"
#include "host/model/dispersion_targets.h"
#include "host/model/field_description.h"

namespace eglider {
namespace {

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

template <class Get>
void write_scalar_series(hid_t group, const char* name, const SampleOutputs& o, const char* units,
                         const char* long_name, Get get) {
  std::vector<double> values(o.results.size());
  for (size_t i = 0; i < values.size(); ++i)
    values[i] = get(o.results[i]);
  h5::Handle d = h5::write_double_dataset(group, name, {values.size()}, values.data());
  h5::write_string_attribute(d, "units", units);
  h5::write_string_attribute(d, "long_name", long_name);
}

template <class Get>
void write_vector_series(hid_t group, const char* name, const SampleOutputs& o, const char* units,
                         const char* long_name, Get get) {
  std::vector<double> values(3 * o.results.size());
  for (size_t i = 0; i < o.results.size(); ++i) {
    const Vec3 v = get(o.results[i]);
    values[3 * i] = v.x;
    values[3 * i + 1] = v.y;
    values[3 * i + 2] = v.z;
  }
  h5::Handle d = h5::write_double_dataset(group, name, {o.results.size(), 3}, values.data());
  h5::write_string_attribute(d, "units", units);
  h5::write_string_attribute(d, "long_name", long_name);
  h5::write_string_attribute(d, "frame", "RIC");
}

// Units of each dispersion target, in the order of DispersionTargetId.
constexpr const char* kTargetUnits[kDispersionTargetCount] = {
    "m", "m s-1", "C", "C kg-1", "kg", "m", "1", "1", "1", "1", "AU", "degree"};

void write_parameters(hid_t samples, const SampleOutputs& o) {
  h5::Handle params = h5::create_group(samples, "params");
  const auto& targets = dispersion_targets();
  for (int id = 0; id < static_cast<int>(targets.size()); ++id) {
    const DispersionTarget& target = targets[id];
    const unsigned bit = dispersion_bit(static_cast<DispersionTargetId>(id));
    if (o.draws.empty() || !(o.draws[0].dispersed_mask & bit))
      continue;
    const size_t n = o.draws.size();
    const size_t dim = static_cast<size_t>(target.dimension);
    std::vector<double> values(n * dim);
    for (size_t i = 0; i < n; ++i)
      for (size_t c = 0; c < dim; ++c)
        values[i * dim + c] = o.draws[i].value[id][c];
    std::vector<hsize_t> dims = {n};
    if (dim == 3)
      dims.push_back(3);
    // Dots do not nest groups: "initial.position" -> "initial_position".
    std::string name(target.name);
    for (char& ch : name)
      ch = ch == '.' ? '_' : ch;
    h5::Handle d = h5::write_double_dataset(params, name, dims, values.data());
    h5::write_string_attribute(d, "units", kTargetUnits[id]);
    h5::write_string_attribute(d, "target", std::string(target.name));
    h5::write_string_attribute(d, "long_name", "value applied to each sample");
  }
}

void write_trajectories(hid_t file, const std::vector<SampleTrajectory>& trajectories) {
  if (trajectories.empty())
    return;
  h5::Handle group = h5::create_group(file, "trajectories");
  h5::write_string_attribute(group, "note",
                             "first samples, re-propagated on the CPU from their applied draws");
  for (const SampleTrajectory& t : trajectories) {
    std::vector<double> rows(7 * t.t_s.size());
    for (size_t k = 0; k < t.t_s.size(); ++k) {
      rows[7 * k] = t.t_s[k];
      for (int c = 0; c < 6; ++c)
        rows[7 * k + 1 + c] = t.states[k].y[c];
    }
    h5::Handle d = h5::write_double_dataset(group, "sample_" + std::to_string(t.sample_index),
                                            {t.t_s.size(), 7}, rows.data());
    h5::write_string_attribute(d, "columns", "t,x,y,z,vx,vy,vz");
    h5::write_string_attribute(d, "units", "s,m,m,m,m s-1,m s-1,m s-1");
    h5::write_string_attribute(d, "frame", "RIC");
  }
}

}  // namespace

h5::Handle create_results_file(const std::string& path, const CampaignSettings& settings,
                               const FieldData* field, const SampleOutputs& o,
                               const OutcomeSummary& summary, const RunInfo& run,
                               const std::vector<SampleTrajectory>& trajectories) {
  h5::Handle file = h5::create_file(path);
  write_output_header(file, kResultsFormat, kResultsFormatVersion);
  h5::write_string_attribute(file, "seed", std::to_string(run.seed));
  h5::write_string_attribute(file, "backend", run.backend);
  h5::write_string_attribute(file, "device", run.device);
  const nlohmann::ordered_json field_json = describe_field(settings.field, field);
  h5::write_double_attribute(file, "field_synthetic", field_json.value("synthetic", false));
  h5::write_string_attribute(file, "field", field_json.dump());

  h5::Handle campaign = h5::create_group(file, "campaign");
  h5::write_string_attribute(
      campaign, "kind", std::string(choice_name(kCampaignKindChoices, settings.campaign.kind)));
  h5::write_string_attribute(campaign, "description", settings.campaign.description);
  h5::write_string_attribute(campaign, "resolved_json", campaign_to_json(settings).dump(2));
  h5::write_string_attribute(campaign, "source_path", settings.source_path);
  h5::write_string_attribute(campaign, "source_toml", file_text(settings.source_path));

  h5::Handle samples = h5::create_group(file, "samples");
  std::vector<int> outcome(o.results.size());
  for (size_t i = 0; i < outcome.size(); ++i)
    outcome[i] = static_cast<int>(o.results[i].outcome);
  h5::Handle outcome_set =
      h5::write_int_dataset(samples, "outcome", {outcome.size()}, outcome.data());
  std::string names;
  for (int k = 0; k < kSampleOutcomeCount; ++k)
    names += (k ? "," : "") + std::string(sample_outcome_name(static_cast<SampleOutcome>(k)));
  h5::write_string_attribute(outcome_set, "names", names);
  h5::write_string_attribute(outcome_set, "units", "1");
  write_scalar_series(samples, "hold_time", o, "s", "first exit from the hold sphere (censored)",
                      [](const SampleResult& r) { return r.hold_time_s; });
  write_scalar_series(samples, "min_altitude", o, "m", "minimum altitude above the body",
                      [](const SampleResult& r) { return r.min_altitude_m; });
  write_scalar_series(samples, "max_excursion", o, "m", "maximum distance from the hold centre",
                      [](const SampleResult& r) { return r.max_excursion_m; });
  write_scalar_series(samples, "t_final", o, "s", "end time of the trajectory",
                      [](const SampleResult& r) { return r.t_final_s; });
  write_vector_series(samples, "final_position", o, "m", "final position",
                      [](const SampleResult& r) { return r.final_position_m; });
  write_vector_series(samples, "final_velocity", o, "m s-1", "final velocity",
                      [](const SampleResult& r) { return r.final_velocity_m_s; });
  write_parameters(samples, o);

  h5::Handle summary_group = h5::create_group(file, "summary");
  h5::write_double_attribute(summary_group, "samples", static_cast<double>(summary.samples));
  for (int k = 0; k < kSampleOutcomeCount; ++k) {
    h5::write_double_attribute(
        summary_group, std::string("count_") + sample_outcome_name(static_cast<SampleOutcome>(k)),
        static_cast<double>(summary.counts[k]));
  }
  h5::write_double_attribute(summary_group, "hold_probability", summary.hold_probability.estimate);
  h5::write_double_vector_attribute(summary_group, "hold_probability_ci95",
                                    {summary.hold_probability.low, summary.hold_probability.high});
  h5::write_double_attribute(summary_group, "runtime_s", run.runtime_s);
  write_trajectories(file, trajectories);
  return file;
}

void write_results_file(const std::string& path, const CampaignSettings& settings,
                        const FieldData* field, const SampleOutputs& outputs,
                        const OutcomeSummary& summary, const RunInfo& run,
                        const std::vector<SampleTrajectory>& trajectories) {
  write_via_partial(path, [&](const std::string& partial) {
    create_results_file(partial, settings, field, outputs, summary, run, trajectories);
  });
}

}  // namespace eglider
