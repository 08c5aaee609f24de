// The shipped shapes are what `eglider body generate` writes (byte for byte, so they can be
// regenerated rather than trusted), and the shipped contact-binary campaign starts at rest on an
// equilibrium of its polyhedron model. The shipped coefficients of the contact binary are what
// `eglider body harmonics` computes from it, and the campaign that uses them sees the
// polyhedron campaign's gravity.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "analysis/analysis_model.h"
#include "host/model/campaign_loader.h"
#include "host/model/harmonics_from_shape.h"
#include "host/model/shape_reader.h"
#include "kernels/physics/potential.h"
#include "tests/shape/shape_test_support.h"
#include "tests/support/temp_dir.h"

namespace eglider {
namespace {

std::string contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST_CASE("The shipped shapes are the generator's output", "[shape]") {
  testing::TempDir dir("eglider-shipped-shapes");
  const std::string shipped = EGLIDER_SOURCE_DIR "/campaigns/shapes/";
  // The comments are those of `eglider body generate` with its defaults.
  write_obj(ellipsoid_mesh({20.0, 12.0, 10.0}, 32, 32), dir.file("e.obj"),
            "eglider body generate: triaxial ellipsoid, semi-axes 20 x 12 x 10 m");
  write_obj(contact_binary_mesh({{12.0, 10.0, 9.0}, {9.0, 8.0, 7.0}, 16.0}, 32, 32),
            dir.file("b.obj"),
            "eglider body generate: contact binary, lobes 12 x 10 x 9 m and 9 x 8 x 7 m, centres "
            "16 m apart, centroid at the origin");
  CHECK(contents(dir.file("e.obj")) == contents(shipped + "ellipsoid.obj"));
  CHECK(contents(dir.file("b.obj")) == contents(shipped + "contact-binary.obj"));
}

TEST_CASE("The contact-binary campaign starts on an equilibrium of its polyhedron",
          "[shape][campaign]") {
  const CampaignSettings s =
      load_campaign_file(EGLIDER_SOURCE_DIR "/campaigns/contact-binary-hover.toml");
  REQUIRE(s.body.gravity == GravityChoice::kPolyhedron);
  const AnalysisModel model = make_analysis_model(s);
  REQUIRE(model.dynamics.gravity.polyhedron.facet_count == 1984);
  const Vec3 r{s.initial.position_m[0], s.initial.position_m[1], s.initial.position_m[2]};
  const PotentialPoint p = evaluate_potential(model, 0.0, r);
  const double gravity = s.body.mu_m3_s2 / dot(r, r);
  // The position is written to 1 mm; the x stiffness 3 N^2 + 2 mu / r^3 turns that into a
  // residual below 1e-5 of the gravity there.
  CHECK(norm(p.gradient_m_s2) < 1e-5 * gravity);
  // The same point is not an equilibrium of the sphere of the same mass.
  DynamicsModel sphere = model.dynamics;
  sphere.gravity.kind = GravityModelKind::kPointMass;
  CHECK(norm(potential_gradient_m_s2(sphere, NoField{}, r)) > 1e-3 * gravity);
}

TEST_CASE("The shipped contact-binary coefficients are computed from the shipped shape",
          "[shape][harmonics]") {
  const HarmonicCoefficientSet shipped = load_harmonic_coefficients(
      EGLIDER_SOURCE_DIR "/campaigns/gravity/contact-binary-degree12.txt");
  const PolyhedronData shape = build_polyhedron(read_shape_file(
      EGLIDER_SOURCE_DIR "/campaigns/shapes/contact-binary.obj", ShapeUnits::kMetre));
  // The file's header: degree 12, R the farthest vertex, the study's GM.
  REQUIRE(shipped.degree == 12);
  CHECK(shipped.reference_radius_m == shape.bounding_radius_m);
  CHECK(shipped.gm_m3_s2 == 0.0017);
  const HarmonicCoefficientSet computed =
      harmonics_from_shape(shape, 12, shape.bounding_radius_m, 0.0017);
  // Another compiler, or another block size of the sums, rounds differently: each coefficient
  // is a sum of 10^5 terms whose partial sums are of order 1, divided by about 10; the
  // coefficients themselves are at most 0.07.
  for (size_t k = 0; k < computed.c.size(); ++k) {
    INFO("index " << k);
    CHECK(shipped.c[k] == Approx(computed.c[k]).epsilon(0.0).margin(1e-14));
    CHECK(shipped.s[k] == Approx(computed.s[k]).epsilon(0.0).margin(1e-14));
  }
}

TEST_CASE("The contact-binary harmonics campaign sees the polyhedron campaign's gravity",
          "[shape][harmonics][campaign]") {
  // The harmonics model points into the coefficients its settings hold: they must outlive it.
  const CampaignSettings polyhedron_campaign =
      load_campaign_file(EGLIDER_SOURCE_DIR "/campaigns/contact-binary-hover.toml");
  const CampaignSettings harmonics_campaign =
      load_campaign_file(EGLIDER_SOURCE_DIR "/campaigns/contact-binary-harmonics.toml");
  const AnalysisModel polyhedron = make_analysis_model(polyhedron_campaign);
  const AnalysisModel harmonics = make_analysis_model(harmonics_campaign);
  REQUIRE(harmonics.dynamics.gravity.kind == GravityModelKind::kSphericalHarmonics);
  // At the hover point and 5 m (the hold radius) from it along each axis, at t = 0 and a day
  // later: the rotational elements keep the body frame on RIC, and degree 12 leaves out terms
  // of order (20.08 / 173)^13, about 1e-12 of the field.
  const Vec3 hover{178.028, 0.0, 0.0};
  const Vec3 offsets[] = {{0, 0, 0}, {5, 0, 0}, {-5, 0, 0}, {0, 5, 0}, {0, 0, -5}};
  double worst = 0.0;
  for (double t : {0.0, 86400.0})
    for (const Vec3& d : offsets) {
      const Vec3 r = hover + d;
      const Vec3 a =
          gravity_acceleration(polyhedron.dynamics.gravity, polyhedron.dynamics.frame, t, r);
      const Vec3 b =
          gravity_acceleration(harmonics.dynamics.gravity, harmonics.dynamics.frame, t, r);
      worst = std::max(worst, norm(b - a) / norm(a));
    }
  WARN("worst relative difference of the gravity " << worst);
  CHECK(worst < 1e-11);
}

}  // namespace
}  // namespace eglider
