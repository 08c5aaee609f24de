#include "host/outputs/equilibria_file.h"

#include <stdexcept>

#include "analysis/stability.h"
#include "host/base/atomic_file.h"
#include "host/base/hdf5.h"
#include "host/base/output_header.h"
#include "host/model/campaign_loader.h"
#include "host/model/field_description.h"
#include "host/model/spacecraft_charge.h"

namespace eglider {
namespace {

// The order of the `class` codes, named in the dataset's `names` attribute.
constexpr StabilityClass kClasses[] = {
    StabilityClass::kStable, StabilityClass::kGyroscopicallyStable, StabilityClass::kUnstable};

nlohmann::ordered_json equilibrium_json(const Equilibrium& e, const SpacecraftSection& spacecraft) {
  const Vec3 r = e.position_m;
  nlohmann::ordered_json j;
  j["position"] = {r.x, r.y, r.z};
  j["qm"] = e.charge_to_mass_C_kg;
  j["spacecraft_potential_V"] = spacecraft_potential_V(spacecraft, e.charge_to_mass_C_kg);
  j["altitude"] = e.altitude_m;
  j["U"] = e.potential_m2_s2;
  j["hessian_eigenvalues"] = e.stability.hessian_eigenvalues_s2;
  nlohmann::ordered_json lambda = nlohmann::ordered_json::array();
  for (const auto& l : e.stability.linear_eigenvalues_rad_s)
    lambda.push_back({l.real(), l.imag()});
  j["linear_eigenvalues"] = lambda;
  j["class"] = stability_class_name(e.stability.stability);
  j["mode_type"] = e.stability.mode_type;
  j["stable_1d"] = e.stable_1d;
  j["collinear"] = e.collinear;
  j["residual"] = norm(e.gradient_m_s2);
  return j;
}

// A dataset of variable-length UTF-8 strings (hdf5.h writes strings as attributes only).
void write_string_dataset(hid_t location, const std::string& name,
                          const std::vector<std::string>& values) {
  h5::Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  const hsize_t count = values.size();
  h5::Handle space(H5Screate_simple(1, &count, nullptr), H5Sclose);
  h5::Handle d(
      H5Dcreate2(location, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
      H5Dclose);
  std::vector<const char*> pointers;
  for (const std::string& v : values)
    pointers.push_back(v.c_str());
  const char* empty = "";
  if (!d.valid() || H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                             pointers.empty() ? &empty : pointers.data()) < 0)
    throw std::runtime_error("HDF5: failed to write dataset '" + name + "'");
}

void write_table(hid_t group, const std::string& name, const std::vector<double>& values,
                 size_t rows, size_t columns, const char* units, const std::string& long_name) {
  std::vector<hsize_t> dims = {rows};
  if (columns > 1)
    dims.push_back(columns);
  const double none = 0.0;  // HDF5 refuses a null buffer even for zero rows
  h5::Handle d =
      h5::write_double_dataset(group, name, dims, values.empty() ? &none : values.data());
  h5::write_string_attribute(d, "units", units);
  h5::write_string_attribute(d, "long_name", long_name);
}

}  // namespace

nlohmann::ordered_json equilibria_json(const EquilibriaReport& report) {
  const CampaignSettings& settings = report.settings;
  nlohmann::ordered_json j;
  j["campaign"] = {{"name", settings.campaign.name}, {"source", settings.source_path}};
  j["field"] = describe_field(settings.field, report.model.field.data.get());
  j["convention"] = kPotentialConvention;
  j["gravity"] = report.model.gravity;
  j["region"] = report.region_m;
  j["qm"] = report.charge_to_mass_C_kg;
  std::vector<double> searched_potential_V;
  for (double qm : report.charge_to_mass_C_kg)
    searched_potential_V.push_back(spacecraft_potential_V(settings.spacecraft, qm));
  j["spacecraft_potential_V"] = searched_potential_V;
  j["spacecraft_potential_note"] = kSpacecraftPotentialNote;
  j["units"] = {{"position", "m (RIC)"},
                {"qm", "C kg-1"},
                {"spacecraft_potential_V", "V"},
                {"altitude", "m"},
                {"U", "m2 s-2"},
                {"hessian_eigenvalues", "s-2"},
                {"linear_eigenvalues", "rad s-1, [real, imaginary] pairs"},
                {"residual", "m s-2 (|grad U|)"},
                {"region", "m (RIC: x0, x1, y0, y1, z0, z1)"}};
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const Equilibrium& e : report.equilibria)
    list.push_back(equilibrium_json(e, settings.spacecraft));
  j["equilibria"] = list;
  return j;
}

void write_equilibria_file(const std::string& path, const EquilibriaReport& report) {
  const CampaignSettings& settings = report.settings;
  const std::vector<Equilibrium>& found = report.equilibria;
  const size_t n = found.size();
  std::vector<double> position, ratio, spacecraft_volts, potential, altitude, curvature, re, im,
      residual;
  std::vector<int> cls, stable_1d, collinear;
  std::vector<std::string> modes;
  for (const Equilibrium& e : found) {
    position.insert(position.end(), {e.position_m.x, e.position_m.y, e.position_m.z});
    ratio.push_back(e.charge_to_mass_C_kg);
    spacecraft_volts.push_back(spacecraft_potential_V(settings.spacecraft, e.charge_to_mass_C_kg));
    potential.push_back(e.potential_m2_s2);
    altitude.push_back(e.altitude_m);
    residual.push_back(norm(e.gradient_m_s2));
    curvature.insert(curvature.end(), e.stability.hessian_eigenvalues_s2.begin(),
                     e.stability.hessian_eigenvalues_s2.end());
    for (const auto& l : e.stability.linear_eigenvalues_rad_s) {
      re.push_back(l.real());
      im.push_back(l.imag());
    }
    cls.push_back(static_cast<int>(e.stability.stability));
    stable_1d.push_back(e.stable_1d ? 1 : 0);
    collinear.push_back(e.collinear ? 1 : 0);
    modes.push_back(e.stability.mode_type);
  }
  write_via_partial(path, [&](const std::string& partial) {
    h5::Handle file = h5::create_file(partial);
    write_output_header(file, kEquilibriaFormat, kEquilibriaFormatVersion);
    const nlohmann::ordered_json field =
        describe_field(settings.field, report.model.field.data.get());
    h5::write_double_attribute(file, "field_synthetic", field.value("synthetic", false));
    h5::write_string_attribute(file, "field", field.dump());
    h5::write_string_attribute(file, "campaign", settings.campaign.name);
    h5::write_string_attribute(file, "campaign_source_path", settings.source_path);
    h5::write_string_attribute(file, "campaign_resolved_json", campaign_to_json(settings).dump(2));

    h5::Handle g = h5::create_group(file, "equilibria");
    h5::write_string_attribute(g, "convention", kPotentialConvention);
    h5::write_string_attribute(g, "gravity", report.model.gravity);
    h5::write_double_vector_attribute(g, "region_m",
                                      {report.region_m.begin(), report.region_m.end()});
    h5::write_double_vector_attribute(g, "searched_charge_to_mass_C_kg",
                                      report.charge_to_mass_C_kg);
    std::vector<double> searched_potential_V;
    for (double qm : report.charge_to_mass_C_kg)
      searched_potential_V.push_back(spacecraft_potential_V(settings.spacecraft, qm));
    h5::write_double_vector_attribute(g, "searched_spacecraft_potential_V", searched_potential_V);
    h5::write_double_attribute(g, "count", static_cast<double>(n));
    write_table(g, "position_m", position, n, 3, "m", "equilibrium position (RIC)");
    write_table(g, "charge_to_mass_C_kg", ratio, n, 1, "C kg-1", "charge-to-mass ratio Q/M");
    write_table(g, "spacecraft_potential_V", spacecraft_volts, n, 1, "V",
                std::string("potential of Q/M: ") + kSpacecraftPotentialNote);
    write_table(g, "potential_m2_s2", potential, n, 1, "m2 s-2", "effective potential U");
    write_table(g, "altitude_m", altitude, n, 1, "m", "altitude above the body's sphere");
    write_table(g, "residual_m_s2", residual, n, 1, "m s-2", "|grad U| at the reported point");
    write_table(g, "hessian_eigenvalues_s2", curvature, n, 3, "s-2",
                "eigenvalues of grad grad U, ascending");
    write_table(g, "linear_eigenvalues_real_rad_s", re, n, 6, "rad s-1",
                "real parts of the 6 x 6 linearisation's eigenvalues (Coriolis included)");
    write_table(g, "linear_eigenvalues_imag_rad_s", im, n, 6, "rad s-1",
                "imaginary parts of the 6 x 6 linearisation's eigenvalues");
    const int zero = 0;
    h5::Handle c = h5::write_int_dataset(g, "class", {n}, cls.empty() ? &zero : cls.data());
    std::string names;
    for (StabilityClass k : kClasses)
      names += (names.empty() ? "" : ",") + std::string(stability_class_name(k));
    h5::write_string_attribute(c, "names", names);
    h5::write_string_attribute(c, "units", "1");
    h5::Handle s =
        h5::write_int_dataset(g, "stable_1d", {n}, stable_1d.empty() ? &zero : stable_1d.data());
    h5::write_string_attribute(s, "long_name", "1 where d2U/dx2 > 0 (study eq. 45-46)");
    h5::write_string_attribute(s, "units", "1");
    h5::Handle l =
        h5::write_int_dataset(g, "collinear", {n}, collinear.empty() ? &zero : collinear.data());
    h5::write_string_attribute(l, "long_name", "1 on the sub-solar line y = z = 0");
    h5::write_string_attribute(l, "units", "1");
    write_string_dataset(g, "mode_type", modes);
  });
}

}  // namespace eglider
