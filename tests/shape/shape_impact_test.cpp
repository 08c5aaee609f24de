// The shape in events: a spacecraft released at rest above an elongated ellipsoid falls onto the
// shape model, not onto the sphere of body.radius, and the impact is located on the facets; the
// engine's samples report their minimum altitude above the shape.
#include <catch2/catch.hpp>

#include <cmath>

#include "host/engine/nominal_propagation.h"
#include "host/engine/sample_runner.h"
#include "host/model/campaign_loader.h"
#include "host/model/shape_store.h"
#include "kernels/fields/analytic_fields.h"
#include "kernels/propagate.h"
#include "tests/shape/shape_test_support.h"
#include "tests/support/campaign_fixture.h"
#include "tests/support/temp_dir.h"

namespace eglider {
namespace {

using testing::CampaignToml;
using testing::TempDir;

// The 20 x 12 x 10 m ellipsoid, 32 x 32: (20, 0, 0) and (0, 12, 0) are vertices of the mesh.
std::string write_ellipsoid(const TempDir& dir) {
  const std::string path = dir.file("ellipsoid.obj");
  write_obj(ellipsoid_mesh({20.0, 12.0, 10.0}, 32, 32), path, "test ellipsoid");
  return path;
}

// The spacecraft is a sphere: it touches the shape when its centre is this far from the mesh.
constexpr double kSpacecraftRadius_m = 0.5;

CampaignToml falling_campaign(const std::string& shape, Vec3 start) {
  CampaignToml campaign = CampaignToml::minimal();
  campaign
      .replace_section("body", {{"gravity", "polyhedron"},
                                {"radius", 10.0},
                                {"shape_file", shape},
                                {"shape_units", "m"},
                                {"density_kg_m3", 2000.0}})
      .set("orbit", "period_days", 1e12)  // frame terms negligible (N ~ 7e-17 rad/s)
      .set("spacecraft", "srp", "none")
      .set("spacecraft", "radius", kSpacecraftRadius_m)
      .set("initial", "position", {start.x, start.y, start.z})
      .set("propagation", {{"duration", 20000.0}, {"max_step", 50.0}, {"event_tolerance", 1e-6}});
  return campaign;
}

TEST_CASE("A fall onto an elongated ellipsoid impacts its shape model", "[polyhedron][events]") {
  TempDir dir("eglider-shape-impact");
  const std::string shape = write_ellipsoid(dir);
  struct Case {
    Vec3 start;
    Vec3 contact;  // where the fall along the axis brings the spacecraft's surface to the mesh
  };
  // Along the long and the middle axis, R_sc above the mesh (20 m and 12 m): the sphere of
  // radius 10 would be met at 10 m + R_sc instead.
  const double h = kSpacecraftRadius_m;
  for (const Case& c : {Case{{40.0, 0.0, 0.0}, {20.0 + h, 0.0, 0.0}},
                        Case{{0.0, 30.0, 0.0}, {0.0, 12.0 + h, 0.0}}}) {
    INFO("start (" << c.start.x << ", " << c.start.y << ", " << c.start.z << ")");
    const CampaignSettings settings =
        parse_campaign_toml(falling_campaign(shape, c.start).str(), dir.file("fall.toml"));
    const NominalTrajectory run = propagate_nominal(settings, 0);
    REQUIRE(run.result.outcome == Outcome::kImpact);
    CHECK(norm(run.result.event.position_m - c.contact) < 1e-3);
    const auto data = load_polyhedron(settings.body.shape_file, settings.body.shape_units);
    CHECK(std::fabs(polyhedron_signed_distance_m(polyhedron_view(*data, 1.0),
                                                 run.result.event.position_m) -
                    kSpacecraftRadius_m) < 1e-6);
  }
}

TEST_CASE("Samples report their minimum altitude above the shape", "[polyhedron][engine]") {
  TempDir dir("eglider-shape-altitude");
  const std::string shape = write_ellipsoid(dir);
  CampaignToml campaign = falling_campaign(shape, {40.0, 0.0, 0.0});
  campaign.set("campaign", {{"samples", 4}, {"backend", "cpu"}})
      .set("propagation", "duration", 600.0);
  const CampaignSettings settings = parse_campaign_toml(campaign.str(), dir.file("alt.toml"));
  RunRequest request{};
  request.samples = 4;
  request.seed = 1;
  request.threads = 1;
  request.backend = BackendChoice::kCpu;
  SampleRunner runner(settings, request);
  SampleOutputs out;
  OutcomeCounts counts{};
  runner.run(0, 4, &out, &counts);
  for (const SampleResult& r : out.results) {
    // Released 20 m above the tip of the long axis (30 m above the sphere of radius 10): after
    // 600 s it has fallen a few centimetres, still about 20 m up.
    CHECK(r.min_altitude_m > 19.0);
    CHECK(r.min_altitude_m <= 20.0);
  }
}

}  // namespace
}  // namespace eglider
