// CampaignSettings -> DispersionPlan: every field of every kind, the target and kind names, the
// latin_hypercube key, and the limits the POD imposes.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "host/base/errors.h"
#include "host/model/campaign_loader.h"
#include "host/model/dispersion_plan_factory.h"
#include "host/model/dispersion_targets.h"
#include "tests/support/campaign_fixture.h"

namespace eglider {
namespace {

using testing::DispersionTable;

// Two lines more than the minimal campaign: the dispersion tables start on line 18, back to back.
CampaignSettings settings_with(const std::vector<DispersionTable>& dispersions) {
  const std::string text = testing::CampaignToml::minimal()
                               .set("campaign", "samples", 100)
                               .set("spacecraft", "mass", 2)
                               .set("initial", "position", {-42, 0, 0})
                               .set("propagation", "duration", 3600)
                               .add_dispersions(dispersions)
                               .str();
  return parse_campaign_toml(text, "plan.toml");
}

TEST_CASE("every dispersion target has an id, a name and a matching dimension", "[dispersion]") {
  REQUIRE(dispersion_targets().size() == static_cast<std::size_t>(kDispersionTargetCount));
  for (std::size_t t = 0; t < dispersion_targets().size(); ++t) {
    const DispersionTarget& target = dispersion_targets()[t];
    const std::optional<DispersionTargetId> id = dispersion_target_id(target.name);
    REQUIRE(id.has_value());
    CHECK(static_cast<std::size_t>(*id) == t);  // the documented order
    CHECK(dispersion_target_name(*id) == target.name);
  }
  CHECK_FALSE(dispersion_target_id("spacecraft.charge_to_mas").has_value());
  CHECK(distribution_kind("truncated_normal") == DistributionKind::kTruncatedNormal);
  CHECK_FALSE(distribution_kind("gaussian").has_value());
}

TEST_CASE("the plan holds each table's resolved parameters", "[dispersion]") {
  const CampaignSettings s = settings_with({
      {"initial.position", "normal", {{"covariance", {{4, 2, 0}, {2, 2, 0}, {0, 0, 0}}}}},
      {"spacecraft.mass", "lognormal", {{"sigma", 0.1}, {"latin_hypercube", true}}},
      {"initial.velocity", "list", {{"values", {{0, 0, 0}, {1e-3, 2e-3, 3e-3}}}}},
      {"field.scale", "truncated_normal", {{"sigma", 0.2}, {"low", 0.5}, {"high", 1.5}}},
      {"spacecraft.c_abs", "list", {{"values", {0.1, 0.2, 0.3}}}},
      {"spacecraft.charge", "uniform", {{"low", -1e-7}, {"high", 1e-7}}},
  });
  const DispersionPlan plan = make_dispersion_plan(s, 500, 99);
  CHECK(plan.seed == 99);
  CHECK(plan.sample_count == 500);
  REQUIRE(plan.entry_count == 6);

  const DispersionEntry& position = plan.entries[0];
  CHECK(position.target == DispersionTargetId::kInitialPosition);
  CHECK(position.kind == DistributionKind::kNormal);
  CHECK(position.dimension == 3);
  CHECK(position.has_covariance);
  CHECK_FALSE(position.latin_hypercube);
  CHECK(position.mean[0] == -42.0);                                   // the nominal position
  const double covariance[3][3] = {{4, 2, 0}, {2, 2, 0}, {0, 0, 0}};  // singular
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double llt = 0.0;
      for (int k = 0; k < 3; ++k)
        llt += position.cholesky[i][k] * position.cholesky[j][k];
      CHECK(llt == Approx(covariance[i][j]).margin(1e-12));
      if (j > i)
        CHECK(position.cholesky[i][j] == 0.0);
    }
  }

  const DispersionEntry& mass = plan.entries[1];
  CHECK(mass.kind == DistributionKind::kLognormal);
  CHECK(mass.dimension == 1);
  CHECK(mass.mean[0] == Approx(std::log(2.0)));
  CHECK(mass.sigma[0] == 0.1);
  CHECK(mass.latin_hypercube);

  const DispersionEntry& velocity = plan.entries[2];
  CHECK(velocity.kind == DistributionKind::kList);
  CHECK(velocity.list_offset == 0);
  CHECK(velocity.list_count == 2);
  CHECK(plan.list_values[4] == 2e-3);

  const DispersionEntry& scale = plan.entries[3];
  CHECK(scale.mean[0] == 1.0);
  CHECK(scale.sigma[0] == 0.2);
  CHECK(scale.low[0] == 0.5);
  CHECK(scale.high[0] == 1.5);

  const DispersionEntry& c_abs = plan.entries[4];
  CHECK(c_abs.list_offset == 6);  // after the velocity list's 6 numbers
  CHECK(c_abs.list_count == 3);
  CHECK(plan.list_values[8] == 0.3);

  const DispersionEntry& charge = plan.entries[5];
  CHECK(charge.kind == DistributionKind::kUniform);
  CHECK(charge.low[0] == -1e-7);
  CHECK(charge.high[0] == 1e-7);
}

TEST_CASE("latin_hypercube is an optional boolean of every distribution", "[dispersion]") {
  const CampaignSettings s = settings_with({
      {"spacecraft.mass", "normal", {{"sigma", 0.1}}},
      {"spacecraft.radius", "uniform", {{"low", 0.06}, {"high", 0.07}, {"latin_hypercube", false}}},
      {"initial.velocity", "list", {{"values", {{0, 0, 0}}}, {"latin_hypercube", true}}},
  });
  CHECK_FALSE(s.dispersions[0].latin_hypercube);
  CHECK_FALSE(s.dispersions[1].latin_hypercube);
  CHECK(s.dispersions[2].latin_hypercube);
  CHECK_THROWS_WITH(
      settings_with({{"spacecraft.mass", "normal", {{"sigma", 0.1}, {"latin_hypercube", "yes"}}}}),
      "plan.toml:22: dispersion[1].latin_hypercube: expected true or false (got "
      "\"yes\")");
}

TEST_CASE("plans beyond the POD limits are refused, naming the table", "[dispersion]") {
  SECTION("list values") {
    std::vector<double> many;
    for (int i = 0; i < 200; ++i)
      many.push_back(i);
    const CampaignSettings s = settings_with({{"spacecraft.charge", "list", {{"values", many}}},
                                              {"spacecraft.mass", "list", {{"values", many}}}});
    CHECK_THROWS_MATCHES(make_dispersion_plan(s, 100, 1), InputError,
                         Catch::Message("plan.toml:22: dispersion[2]: the list values of all "
                                        "[[dispersion]] tables exceed the limit of 256 numbers "
                                        "(a 3-vector counts 3): this table brings them to 400"));
  }
  SECTION("table count") {
    CampaignSettings s = settings_with({{"spacecraft.mass", "normal", {{"sigma", 0.1}}}});
    for (int i = 1; i <= kMaxDispersions; ++i) {
      DispersionSpec spec = s.dispersions[0];
      spec.line = 100 + i;
      s.dispersions.push_back(spec);
    }
    CHECK_THROWS_MATCHES(make_dispersion_plan(s, 100, 1), InputError,
                         Catch::Message("plan.toml:116: dispersion[17]: at most 16 "
                                        "[[dispersion]] tables per campaign (got 17)"));
  }
  SECTION("latin_hypercube sample count") {
    const CampaignSettings s =
        settings_with({{"spacecraft.mass", "normal", {{"sigma", 0.1}, {"latin_hypercube", true}}}});
    CHECK_NOTHROW(make_dispersion_plan(s, 1, 1));
    CHECK_NOTHROW(make_dispersion_plan(s, kMaxLatinHypercubeSamples, 1));
    CHECK_THROWS_MATCHES(make_dispersion_plan(s, 0, 1), InputError,
                         Catch::Message("plan.toml:18: dispersion[1]: latin_hypercube needs 1 to "
                                        "2^40 samples, one stratum each (got 0)"));
    CHECK_THROWS_AS(make_dispersion_plan(s, kMaxLatinHypercubeSamples + 1, 1), InputError);
  }
}

TEST_CASE("truncated normals that cannot be drawn are refused", "[dispersion]") {
  const auto truncated = [](double sigma, double low, double high) {
    return settings_with(
        {{"field.scale", "truncated_normal", {{"sigma", sigma}, {"low", low}, {"high", high}}}});
  };
  CHECK_NOTHROW(make_dispersion_plan(truncated(0.01, 1.3, 1.4), 10, 1));
  CHECK_THROWS_MATCHES(
      make_dispersion_plan(truncated(0.01, 1.4, 1.5), 10, 1), InputError,
      Catch::Message("plan.toml:18: dispersion[1]: [low, high] = [1.4, 1.5] lies more than 37 "
                     "sigma from the mean 1 (sigma 0.01): N(mean, sigma^2) gives it no "
                     "representable probability"));
  CHECK_NOTHROW(make_dispersion_plan(truncated(0, 0.5, 1.5), 10, 1));
  CHECK_THROWS_MATCHES(
      make_dispersion_plan(truncated(0, 1.5, 2.5), 10, 1), InputError,
      Catch::Message("plan.toml:18: dispersion[1]: sigma = 0 puts every draw at the mean 1, "
                     "outside [low, high] = [1.5, 2.5]"));
}

}  // namespace
}  // namespace eglider
