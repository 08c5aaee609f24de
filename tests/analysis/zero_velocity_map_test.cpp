// Zero-velocity maps against closed forms: U of a uniform field (study eq. 37 written out), the
// body and field-domain masks, thread-count invariance, and the Hill points of physics_refs.md
// section 6 marked on a field-free map.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "analysis/zero_velocity_map.h"
#include "host/base/hdf5.h"
#include "host/model/campaign_loader.h"
#include "host/outputs/zvc_file.h"
#include "kernels/physics/constants.h"
#include "tests/support/campaign_fixture.h"
#include "tests/support/temp_dir.h"

namespace eglider {
namespace {

// The reference asteroid and spacecraft (study Tables 1-2) at 1 AU, N from a 365.25-day year
// or, with `orbit` empty, from Kepler's third law at 1 AU.
AnalysisModel model_of(const std::string& srp, const testing::TomlKeys& field,
                       const testing::TomlKeys& orbit = {{"period_days", 365.25}}) {
  const std::string text = testing::CampaignToml::minimal()
                               .set("orbit", "semi_major_axis_au", 1.0)
                               .set("orbit", orbit)
                               .set("spacecraft", "srp", srp)
                               .set("field", field)
                               .set("initial", "position", {-42.0, 0.0, 0.0})
                               .set("propagation", "duration", 1.0)
                               .str();
  return make_analysis_model(parse_campaign_toml(text, "<test>"));
}

const double kMu = 0.0017;
const double kRadius = 14.0;
// The fixture's spacecraft radius: pixels within kRadius + kSpacecraftRadius are masked, where
// the spacecraft would touch the body (the propagators' impact sphere).
const double kSpacecraftRadius = 0.065;
const double kN = 2.0 * constants::kPi / (365.25 * constants::kSecondsPerDay);
// Cannonball SRP at 1 AU (study eq. 25): (Phi / c) pi R^2 (C_ps + 13/9 C_pd + C_pa) / M, along +x.
const double kSrp = 1361.0 / constants::kSpeedOfLight_m_s * constants::kPi * 0.065 * 0.065 *
                    (0.43 + 13.0 / 9.0 * 0.43 + 0.14) / 1.33;

ZeroVelocityMapSettings cpu_settings(MapPlane plane, double offset_m, std::array<double, 4> extent,
                                     int columns, int rows, int threads = 2) {
  ZeroVelocityMapSettings s;
  s.plane = plane;
  s.offset_m = offset_m;
  s.extent_m = extent;
  s.columns = columns;
  s.rows = rows;
  s.backend = BackendChoice::kCpu;
  s.threads = threads;
  return s;
}

Vec3 pixel_position(const ZeroVelocityMap& map, int i, int j) {
  return plane_point_m(map.axes, map.axis0_m[i], map.axis1_m[j]);
}

TEST_CASE("U of a uniform field equals the closed form of eq. 37 at every pixel", "[zvc]") {
  const Vec3 e{0.1, -0.02, 0.05};
  const double qm = -1e-5;
  const AnalysisModel model =
      model_of("cannonball", {{"source", "uniform"}, {"uniform", {0.1, -0.02, 0.05}}});
  // An xz plane at y = 7 m on a 10 m lattice (x = -60 .. 60, z = -40 .. 40): every node lands
  // on a whole number of metres, e.g. (-40, 7, 0) and (30, 7, -20).
  const ZeroVelocityMap map = compute_zero_velocity_map(
      model, qm, cpu_settings(MapPlane::kXZ, 7.0, {-60, 60, -40, 40}, 13, 9));
  REQUIRE(map.columns() == 13);
  REQUIRE(map.rows() == 9);
  CHECK(map.axis0_m[2] == -40.0);
  CHECK(map.axis1_m[2] == -20.0);
  int checked = 0;
  for (int j = 0; j < map.rows(); ++j)
    for (int i = 0; i < map.columns(); ++i) {
      const Vec3 r = pixel_position(map, i, j);
      CHECK(r.y == 7.0);
      const size_t k = static_cast<size_t>(j) * map.columns() + i;
      if (norm(r) < kRadius)
        continue;
      // U = -mu/r - N^2/2 (3x^2 - z^2) + (Q/M)(-E . r) - a_p x. The tolerance is relative to the
      // sum of the terms' magnitudes: the rounding scale of a sum whose terms may cancel.
      const double terms[4] = {-kMu / norm(r), -0.5 * kN * kN * (3 * r.x * r.x - r.z * r.z),
                               qm * -dot(e, r), -kSrp * r.x};
      const double expected = terms[0] + terms[1] + terms[2] + terms[3];
      const double scale =
          std::abs(terms[0]) + std::abs(terms[1]) + std::abs(terms[2]) + std::abs(terms[3]);
      CHECK(std::abs(map.potential_m2_s2[k] - expected) <= 1e-12 * scale);
      CHECK(map.flags[k] == kMapPixelOk);
      ++checked;
    }
  CHECK(checked > 100);
  CHECK(map.backend == "cpu");
}

TEST_CASE("Pixels inside the body are NaN and flagged, and only those", "[zvc]") {
  const AnalysisModel model = model_of("cannonball", {{"source", "none"}});
  // 2 m lattice over +-20 m: (0, 0), (-12, 6) (r = 13.4) inside; (14, 0) on the body's sphere is
  // inside the impact sphere of radius 14.065 m; (10, 10) (r = 14.14) outside.
  const ZeroVelocityMap map = compute_zero_velocity_map(
      model, 0.0, cpu_settings(MapPlane::kXY, 0.0, {-20, 20, -20, 20}, 21, 21));
  int inside = 0;
  for (int j = 0; j < map.rows(); ++j)
    for (int i = 0; i < map.columns(); ++i) {
      const Vec3 r = pixel_position(map, i, j);
      const size_t k = static_cast<size_t>(j) * map.columns() + i;
      const double impact = kRadius + kSpacecraftRadius;
      const bool in_body = dot(r, r) < impact * impact;
      CHECK(std::isnan(map.potential_m2_s2[k]) == in_body);
      CHECK(map.flags[k] == (in_body ? kMapPixelInsideBody : kMapPixelOk));
      inside += in_body;
    }
  // Lattice points (2a, 2b) with 4 (a^2 + b^2) < 14.065^2, i.e. a^2 + b^2 <= 49: the 145 of the
  // Gauss circle count for a^2 + b^2 < 49, plus the 4 points (+-7, 0), (0, +-7) on it.
  CHECK(inside == 149);
  CHECK(std::isfinite(map.min_potential_m2_s2));
  CHECK(map.min_potential_m2_s2 < map.max_potential_m2_s2);
}

TEST_CASE("Pixels outside the study grid use the zero field and are flagged", "[zvc]") {
  const AnalysisModel model =
      model_of("cannonball", {{"source", "synthetic"}, {"model", "study-calibrated"}});
  const auto region = default_analysis_region_m(model);  // x -56 .. 112, y and z -42 .. 42
  CHECK(default_map_extent_m(model, MapPlane::kXY) ==
        std::array<double, 4>{region[0], region[1], region[2], region[3]});
  // The default campaign's hover charge at x = -42 m (campaigns/default.toml, from eglider
  // hover): an input; the check is the zero field outside the grid.
  const double qm = -5.05072e-6;
  const ZeroVelocityMap map = compute_zero_velocity_map(
      model, qm, cpu_settings(MapPlane::kXY, 0.0, {-100, 150, -60, 60}, 26, 13));
  int outside = 0;
  for (int j = 0; j < map.rows(); ++j)
    for (int i = 0; i < map.columns(); ++i) {
      const Vec3 r = pixel_position(map, i, j);
      const size_t k = static_cast<size_t>(j) * map.columns() + i;
      const bool out_of_grid = r.x < region[0] || r.x > region[1] || std::abs(r.y) > region[3];
      if (norm(r) < kRadius)
        continue;
      CHECK(map.flags[k] == (out_of_grid ? kMapPixelOutsideField : kMapPixelOk));
      if (out_of_grid) {
        // Zero field: U = -mu/r - 3/2 N^2 x^2 - a_p x in the plane z = 0.
        const double expected = -kMu / norm(r) - 1.5 * kN * kN * r.x * r.x - kSrp * r.x;
        CHECK(map.potential_m2_s2[k] == Approx(expected).epsilon(1e-12));
        ++outside;
      }
    }
  CHECK(outside > 100);
}

TEST_CASE("The CPU map is identical for any thread count", "[zvc]") {
  const AnalysisModel model =
      model_of("cannonball", {{"source", "synthetic"}, {"model", "study-calibrated"}});
  const auto extent = default_map_extent_m(model, MapPlane::kXZ);
  const double qm = -5.05072e-6;  // the default campaign's hover charge, an input
  const ZeroVelocityMap one =
      compute_zero_velocity_map(model, qm, cpu_settings(MapPlane::kXZ, 3.3, extent, 97, 61, 1));
  for (int threads : {2, 7}) {
    const ZeroVelocityMap many = compute_zero_velocity_map(
        model, qm, cpu_settings(MapPlane::kXZ, 3.3, extent, 97, 61, threads));
    REQUIRE(many.potential_m2_s2.size() == one.potential_m2_s2.size());
    size_t differing = 0;
    for (size_t k = 0; k < one.potential_m2_s2.size(); ++k) {
      const double a = one.potential_m2_s2[k], b = many.potential_m2_s2[k];
      differing += !(a == b || (std::isnan(a) && std::isnan(b)));
    }
    CHECK(differing == 0);
    CHECK(many.flags == one.flags);
  }
}

TEST_CASE("The Hill points are marked on a field-free map as unstable", "[zvc]") {
  // No field, no SRP: U = -mu/r - N^2/2 (3x^2 - z^2), stationary at x = +-(mu / 3N^2)^(1/3)
  // (2426.968 m with Kepler's N at 1 AU, physics_refs.md section 6), where U = -3/2 mu/|x| and
  // so C = 2U = -3 mu/|x|.
  const AnalysisModel model = model_of("none", {{"source", "none"}}, {});
  const double n = std::sqrt(constants::kSunGravitationalParameter_m3_s2 /
                             std::pow(constants::kAstronomicalUnit_m, 3));
  ZeroVelocityMap map = compute_zero_velocity_map(
      model, 0.0, cpu_settings(MapPlane::kXY, 0.0, {-3000, 3000, -3000, 3000}, 61, 61));
  mark_equilibria(model, 2, &map);
  const double hill_m = std::cbrt(kMu / (3.0 * n * n));
  CHECK(hill_m == Approx(2426.968).margin(1e-3));
  REQUIRE(map.equilibria.size() == 2);
  for (int k = 0; k < 2; ++k) {
    const Equilibrium& q = map.equilibria[k].equilibrium;
    const double sign = k == 0 ? -1.0 : 1.0;  // sorted by x
    CHECK(q.position_m.x == Approx(sign * hill_m).epsilon(1e-8));
    CHECK(std::abs(q.position_m.y) < 1e-6);
    CHECK(std::abs(q.position_m.z) < 1e-6);
    CHECK(q.stability.stability == StabilityClass::kUnstable);
    CHECK(q.stability.mode_type == "saddle x center x center");
    CHECK(map.equilibria[k].jacobi_C_m2_s2 == Approx(-3.0 * kMu / hill_m).epsilon(1e-10));
  }
}

TEST_CASE("The HDF5 file holds the map, its axes, the mask and the equilibria", "[zvc]") {
  const AnalysisModel model = model_of("none", {{"source", "none"}}, {});
  ZeroVelocityMap map = compute_zero_velocity_map(
      model, 0.0, cpu_settings(MapPlane::kXZ, 0.0, {-3000, 3000, -1000, 1000}, 31, 11));
  mark_equilibria(model, 2, &map);
  REQUIRE(map.equilibria.size() == 2);  // the Hill points, on the xz plane too
  const testing::TempDir dir("zvc-file");
  const std::string path = dir.file("map.h5");
  write_zero_velocity_map_file(path, map, "<test>", {{"source", "none"}, {"synthetic", false}});
  CHECK_FALSE(std::filesystem::exists(path + ".partial"));

  const h5::Handle file = h5::open_file_read(path);
  CHECK(h5::read_string_attribute(file, "format") == "eglider-zvc");
  CHECK(h5::read_double_attribute(file, "field_synthetic") == 0.0);
  const h5::Handle group = h5::open_group(file, "zvc");
  CHECK(h5::read_string_attribute(group, "plane") == "xz");
  CHECK(h5::read_string_attribute(group, "normal_axis") == "y");
  CHECK(h5::read_string_attribute(group, "convention") == kPotentialConvention);
  const h5::Handle u = h5::open_dataset(group, "U_m2_s2");
  CHECK(h5::dataset_dims(u) == std::vector<hsize_t>{11, 31});  // [rows][columns]
  const std::vector<double> stored = h5::read_double_dataset(u);
  REQUIRE(stored.size() == map.potential_m2_s2.size());
  for (size_t k = 0; k < stored.size(); ++k) {
    const double expected = map.potential_m2_s2[k];
    CHECK((stored[k] == expected || (std::isnan(stored[k]) && std::isnan(expected))));
  }
  const h5::Handle axis1 = h5::open_dataset(group, "axis1_m");
  CHECK(h5::read_string_attribute(axis1, "ric_axis") == "z");
  CHECK(h5::read_double_dataset(axis1) == map.axis1_m);
  const std::vector<double> mask = h5::read_double_dataset(h5::open_dataset(group, "mask"));
  // The centre pixel (x = 0, z = 0) is inside the body; no field, so nothing else is masked.
  CHECK(mask[5 * 31 + 15] == kMapPixelInsideBody);
  CHECK(std::count(mask.begin(), mask.end(), 0.0) == 31 * 11 - 1);
  const h5::Handle equilibria = h5::open_group(group, "equilibria");
  const std::vector<double> c =
      h5::read_double_dataset(h5::open_dataset(equilibria, "jacobi_C_m2_s2"));
  REQUIRE(c.size() == 2);
  CHECK(c[0] == map.equilibria[0].jacobi_C_m2_s2);
  CHECK(h5::read_double_dataset(h5::open_dataset(equilibria, "class")) ==
        std::vector<double>{2.0, 2.0});  // unstable
  CHECK(h5::dataset_dims(h5::open_dataset(equilibria, "position_m")) == std::vector<hsize_t>{2, 3});
}

TEST_CASE("Bad map settings are refused naming the option", "[zvc]") {
  const AnalysisModel model = model_of("none", {{"source", "none"}});
  auto s = cpu_settings(MapPlane::kXY, 0.0, {-10, 10, -10, 10}, 1, 8);
  CHECK_THROWS_WITH(compute_zero_velocity_map(model, 0.0, s), Catch::Contains("--resolution"));
  s.columns = 16385;
  CHECK_THROWS_WITH(compute_zero_velocity_map(model, 0.0, s), Catch::Contains("16384"));
  s.columns = 8;
  s.extent_m = {10, 10, -10, 10};
  CHECK_THROWS_WITH(compute_zero_velocity_map(model, 0.0, s), Catch::Contains("--extent"));
}

}  // namespace
}  // namespace eglider
