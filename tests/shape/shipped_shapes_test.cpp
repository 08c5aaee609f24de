// The shipped shapes are what `eglider body generate` writes (byte for byte, so they can be
// regenerated rather than trusted), and the shipped contact-binary campaign starts at rest on an
// equilibrium of its polyhedron model.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "analysis/analysis_model.h"
#include "host/model/campaign_loader.h"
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

}  // namespace
}  // namespace eglider
