// generate_synthetic_field: the study grid, node values, metadata, mirror checks, and how well
// trilinear sampling of the generated grid follows the analytic model.
#include <catch2/catch.hpp>

#include <cmath>

#include "fields/synthetic/pic_like_model.h"
#include "fields/synthetic/synthetic_grid.h"
#include "fields/synthetic/synthetic_registry.h"
#include "host/base/errors.h"

namespace eglider {
namespace {

constexpr double kRadius = 14.0;

Vec3 node_ric(const GridGeometry& g, int i, int j, int k) {
  return Vec3{i * g.spacing_m.x, j * g.spacing_m.y, k * g.spacing_m.z} + g.grid_origin_m -
         g.body_center_grid_m;
}

const double* node_values(const FieldData& f, int i, int j, int k) {
  const int nx = f.geometry.nodes[0], ny = f.geometry.nodes[1];
  return &f.nodes[4 * (i + static_cast<std::size_t>(nx) * (j + static_cast<std::size_t>(ny) * k))];
}

TEST_CASE("study_grid is the paper's quarter PIC grid", "[synthetic]") {
  const GridGeometry g = study_grid();
  CHECK(g.nodes[0] == 121);
  CHECK(g.nodes[1] == 31);
  CHECK(g.nodes[2] == 31);
  CHECK(g.spacing_m.x == 1.4);
  CHECK(g.spacing_m.y == 1.4);
  CHECK(g.spacing_m.z == 1.4);
  CHECK(g.body_center_grid_m.x == 56.0);
  CHECK(g.symmetry == FieldSymmetry::kQuarterYZ);
  // RIC extent: x from -56 to +112 m (downstream), y and z from 0 to 42 m.
  CHECK(node_ric(g, 0, 0, 0).x == Approx(-56.0));
  CHECK(node_ric(g, 120, 30, 30).x == Approx(112.0));
  CHECK(node_ric(g, 120, 30, 30).y == Approx(42.0));
}

TEST_CASE("generate_synthetic_field fills the study grid from pic-like", "[synthetic]") {
  const PicLikeModel model(nlohmann::json::object(), kRadius);
  const FieldData field = generate_synthetic_field(model, study_grid());
  CHECK(field.metadata.source == "synthetic:pic-like");
  CHECK(field.metadata.synthetic);
  CHECK(field.metadata.model_parameters == model.resolved_parameters());
  CHECK(field.metadata.model_parameters["sheath_minimum_height_m"] == 2.0);
  CHECK(field.metadata.plasma_parameters["solar_wind_debye_length_m"] == 12.17);
  CHECK(field.metadata.provenance.find("not PIC data") != std::string::npos);

  SECTION("node values are the model's, the body interior included") {
    const GridGeometry& g = field.geometry;
    for (int i : {0, 10, 31, 40, 45, 50, 80, 120})
      for (int j : {0, 3, 9, 30})
        for (int k : {0, 4, 30}) {
          const FieldPointValue v = model.evaluate(node_ric(g, i, j, k));
          const double* n = node_values(field, i, j, k);
          INFO("node (" << i << ", " << j << ", " << k << ")");
          CHECK(n[0] == v.e_field_V_m.x);
          CHECK(n[1] == v.e_field_V_m.y);
          CHECK(n[2] == v.e_field_V_m.z);
          CHECK(n[3] == v.potential_V);
        }
    // Node (40, 3, 0) is 4.2 m from the centre: inside, E = 0, phi from the surface above it.
    const double* inside = node_values(field, 40, 3, 0);
    CHECK(inside[0] == 0.0);
    CHECK(inside[3] == Approx(model.evaluate({0.0, kRadius, 0.0}).potential_V).epsilon(1e-12));
  }

  SECTION("trilinear sampling near x = -42 m is within the interpolation bound") {
    // Trilinear error <= h^2/8 (|f_xx| + |f_yy| + |f_zz|) over the cell, for phi and for each E
    // component (E is interpolated from exact node values). Bound with the second derivatives
    // at the point times 2: they vary by far less than 2x over one 1.4 m cell 28 m up.
    const GridField view = field.view();
    const double h = 1.4, d = 1e-2;
    for (Vec3 r : {Vec3{-42.3, 0.7, 0.35}, Vec3{-41.65, -0.5, 0.9}, Vec3{-42.7, 0.7, 0.7}}) {
      const FieldPointValue exact = model.evaluate(r);
      const FieldSample s = view.sample(r);
      REQUIRE(s.inside_domain);
      double phi_curvature = 0.0, e_curvature = 0.0;
      for (Vec3 e : {Vec3{d, 0, 0}, Vec3{0, d, 0}, Vec3{0, 0, d}}) {
        const FieldPointValue plus = model.evaluate(r + e), minus = model.evaluate(r - e);
        phi_curvature +=
            std::fabs(plus.potential_V - 2.0 * exact.potential_V + minus.potential_V) / (d * d);
        e_curvature +=
            norm(plus.e_field_V_m - 2.0 * exact.e_field_V_m + minus.e_field_V_m) / (d * d);
      }
      const double phi_error = s.potential_V - exact.potential_V;
      const double e_error = norm(s.e_field_V_m - exact.e_field_V_m);
      INFO("r = (" << r.x << ", " << r.y << ", " << r.z << "): phi error " << phi_error << " V of "
                   << exact.potential_V << ", E error " << e_error << " V/m of "
                   << norm(exact.e_field_V_m));
      CHECK(std::fabs(phi_error) <= 2.0 * h * h / 8.0 * phi_curvature);
      CHECK(e_error <= 2.0 * h * h / 8.0 * e_curvature);
    }
    // Measured (docs/synthetic-fields.md): at (-42.3, 0.7, 0.35) phi is off by 1.5e-4 V of
    // -0.157 V and E_x by 0.09 % of 0.0150 V/m.
    const Vec3 r{-42.3, 0.7, 0.35};
    CHECK(std::fabs(view.sample(r).potential_V - model.evaluate(r).potential_V) < 3e-4);
    CHECK(std::fabs(view.sample(r).e_field_V_m.x / model.evaluate(r).e_field_V_m.x - 1.0) < 2e-3);
  }
}

TEST_CASE("generate_synthetic_field refuses mirrored grids for asymmetric models", "[synthetic]") {
  const auto tilted = make_synthetic_model("uniform", {{"e_field_V_m", {0.1, 0.2, 0.0}}}, kRadius);
  CHECK_THROWS_AS(generate_synthetic_field(*tilted, study_grid()), InputError);
  CHECK_THROWS_WITH(generate_synthetic_field(*tilted, study_grid()),
                    Catch::Contains("mirrors about y = 0"));
  GridGeometry full = study_grid();
  full.symmetry = FieldSymmetry::kNone;
  full.nodes[1] = full.nodes[2] = 5;
  full.body_center_grid_m = {56.0, 2.8, 2.8};
  const FieldData field = generate_synthetic_field(*tilted, full);
  // phi linear in r: trilinear sampling reproduces it exactly.
  const Vec3 r{-3.3, 1.1, -0.4};
  CHECK(field.view().sample(r).potential_V == Approx(-(0.1 * r.x + 0.2 * r.y)).margin(1e-12));
  CHECK(field.metadata.source == "synthetic:uniform");
  CHECK(field.metadata.plasma_parameters.empty());

  const auto along_x = make_synthetic_model("uniform", {{"e_field_V_m", {0.1, 0.0, 0.0}}}, 0.0);
  CHECK_NOTHROW(generate_synthetic_field(*along_x, study_grid()));
}

}  // namespace
}  // namespace eglider
