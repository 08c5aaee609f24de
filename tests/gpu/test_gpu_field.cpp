// The texture path against the CPU FP64 path. The texture holds float4 texels, so:
// - on float-representable node values, precise mode (point fetches + FP64 trilinear) must equal
//   the CPU sampler to FP64 rounding;
// - on FP64 data, precise mode differs only by the float rounding of the nodes (~6e-8 relative);
// - hardware filtering rounds its weights to 8 fractional bits: errors up to ~1/512 of the
//   variation across a cell.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "fields/field_data.h"
#include "fields/synthetic/synthetic_grid.h"
#include "fields/synthetic/synthetic_registry.h"
#include "kernels/gpu/gpu_field.h"
#include "kernels/gpu/gpu_propagate.h"

namespace eglider {
namespace {

// A smooth sheath-like field on the study's quarter grid (121 x 31 x 31 nodes of 1.4 m, body
// centre at (56, 0, 0)): a screened potential with a sunward asymmetry. Only its smoothness
// matters here; E is -grad phi analytically.
FieldData study_like_field(bool round_to_float) {
  FieldData field;
  GridGeometry& g = field.geometry;
  g.nodes[0] = 121;
  g.nodes[1] = 31;
  g.nodes[2] = 31;
  g.spacing_m = {1.4, 1.4, 1.4};
  g.grid_origin_m = {0.0, 0.0, 0.0};
  g.body_center_grid_m = {56.0, 0.0, 0.0};
  g.symmetry = FieldSymmetry::kQuarterYZ;
  field.nodes.resize(4ull * 121 * 31 * 31);
  const double lambda = 12.17, a0 = -17.0 * 14.0, a1 = 26.0 * 14.0 * 14.0;
  for (int k = 0; k < 31; ++k)
    for (int j = 0; j < 31; ++j)
      for (int i = 0; i < 121; ++i) {
        Vec3 r{i * 1.4 - 56.0, j * 1.4, k * 1.4};
        if (norm(r) < 14.0)
          r = (14.0 / norm(r)) * r;  // continue the surface value inside
        const double d = norm(r), mu = -r.x / d, e = std::exp(-(d - 14.0) / lambda);
        // phi = (a0/d + a1 mu/d^2) e; E = -grad phi.
        const double phi = (a0 / d + a1 * mu / (d * d)) * e;
        const double dphi_dd = (-a0 / (d * d) - 2.0 * a1 * mu / (d * d * d)) * e - phi / lambda;
        const Vec3 rhat = (1.0 / d) * r;
        const Vec3 dmu = (1.0 / d) * (Vec3{-1.0, 0.0, 0.0} - mu * rhat);
        const Vec3 grad = dphi_dd * rhat + (a1 / (d * d) * e) * dmu;
        double values[4] = {-grad.x, -grad.y, -grad.z, phi};
        double* n = &field.nodes[4ull * (i + 121ull * (j + 31ull * k))];
        for (int c = 0; c < 4; ++c)
          n[c] = round_to_float ? static_cast<double>(static_cast<float>(values[c])) : values[c];
      }
  return field;
}

std::vector<Vec3> random_points(int count) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> x(-56.0, 112.0), yz(-42.0, 42.0);
  std::vector<Vec3> points;
  while (static_cast<int>(points.size()) < count) {
    const Vec3 r{x(rng), yz(rng), yz(rng)};
    if (norm(r) > 14.0)
      points.push_back(r);
  }
  return points;
}

struct ErrorStats {
  double max_e_rel, rms_e_rel, max_phi_abs;
};

ErrorStats compare(const GridField& cpu, const std::vector<FieldGradientSample>& gpu,
                   const std::vector<Vec3>& points) {
  double max_e = 0.0, sum_sq = 0.0, max_phi = 0.0;
  for (size_t p = 0; p < points.size(); ++p) {
    const FieldSample ref = cpu.sample(points[p]);
    const double scale = std::max(norm(ref.e_field_V_m), 1e-3);
    const double e = norm(gpu[p].value.e_field_V_m - ref.e_field_V_m) / scale;
    max_e = std::max(max_e, e);
    sum_sq += e * e;
    max_phi = std::max(max_phi, std::fabs(gpu[p].value.potential_V - ref.potential_V));
  }
  return {max_e, std::sqrt(sum_sq / points.size()), max_phi};
}

TEST_CASE("Precise texture mode equals the CPU path on float-representable nodes", "[gpu]") {
  const FieldData field = study_like_field(true);
  const std::vector<Vec3> points = random_points(100000);
  const auto gpu = sample_field_gpu(field.view(), TextureMode::kPrecise, points);
  const GridField cpu = field.view();
  for (size_t p = 0; p < points.size(); ++p) {
    const FieldGradientSample ref = cpu.sample_with_gradient(points[p]);
    REQUIRE(gpu[p].value.inside_domain == ref.value.inside_domain);
    REQUIRE(gpu[p].value.potential_V == Approx(ref.value.potential_V).margin(1e-12));
    REQUIRE(gpu[p].value.e_field_V_m.y == Approx(ref.value.e_field_V_m.y).margin(1e-12));
    REQUIRE(gpu[p].grad_e_V_m2.m[0][1] == Approx(ref.grad_e_V_m2.m[0][1]).margin(1e-12));
  }
}

TEST_CASE("Texture modes against the CPU FP64 path on a sheath-like study grid", "[gpu]") {
  const FieldData field = study_like_field(false);
  const std::vector<Vec3> points = random_points(100000);
  const GridField cpu = field.view();
  const ErrorStats precise =
      compare(cpu, sample_field_gpu(cpu, TextureMode::kPrecise, points), points);
  const ErrorStats hardware =
      compare(cpu, sample_field_gpu(cpu, TextureMode::kHardwareLinear, points), points);
  std::printf(
      "texture error vs CPU FP64 (1e5 points): precise |dE|/|E| max %.2e rms %.2e, "
      "|dphi| max %.2e V; hardware-linear |dE|/|E| max %.2e rms %.2e, |dphi| max %.2e V\n",
      precise.max_e_rel, precise.rms_e_rel, precise.max_phi_abs, hardware.max_e_rel,
      hardware.rms_e_rel, hardware.max_phi_abs);
  // float rounding of the nodes: 2^-24 relative per node value.
  CHECK(precise.max_e_rel < 1e-6);
  CHECK(precise.max_phi_abs < 1e-5);
  // 8-bit weights: worse than precise by orders of magnitude, yet bounded by the cell variation.
  CHECK(hardware.rms_e_rel > 10.0 * precise.rms_e_rel);
  CHECK(hardware.max_e_rel < 0.05);
}

// The realistic case docs/field-format.md quotes: the synthetic pic-like field on the study grid.
TEST_CASE("Texture modes against the CPU FP64 path on the pic-like field", "[gpu]") {
  const auto model = make_synthetic_model("pic-like", nlohmann::json::object(), 14.0);
  const FieldData field = generate_synthetic_field(*model, study_grid());
  const std::vector<Vec3> points = random_points(100000);
  const GridField cpu = field.view();
  const ErrorStats precise =
      compare(cpu, sample_field_gpu(cpu, TextureMode::kPrecise, points), points);
  const ErrorStats hardware =
      compare(cpu, sample_field_gpu(cpu, TextureMode::kHardwareLinear, points), points);
  std::printf(
      "pic-like texture error vs CPU FP64 (1e5 points): precise |dE|/|E| max %.2e rms "
      "%.2e, |dphi| max %.2e V; hardware-linear |dE|/|E| max %.2e rms %.2e, |dphi| max "
      "%.2e V\n",
      precise.max_e_rel, precise.rms_e_rel, precise.max_phi_abs, hardware.max_e_rel,
      hardware.rms_e_rel, hardware.max_phi_abs);
  CHECK(precise.max_e_rel < 1e-5);
  CHECK(precise.max_phi_abs < 1e-5);
  CHECK(hardware.rms_e_rel > 10.0 * precise.rms_e_rel);
}

// The Monte Carlo kernels sample the grid through the cell cache: it must change nothing.
TEST_CASE("The cell-cached texture path is bit-identical to the precise texture path", "[gpu]") {
  const FieldData field = study_like_field(false);
  const GridField cpu = field.view();
  // 4096 walks of 64 points: small steps (cell kept) with jumps (cell changed), across mirror
  // planes and the domain's faces.
  const int walks = 4096, length = 64;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> step(0.0, 0.4);
  std::uniform_real_distribution<double> x(-70.0, 130.0), yz(-50.0, 50.0);
  std::vector<Vec3> start(walks);
  for (Vec3& r : start)
    r = {x(rng), yz(rng), yz(rng)};
  std::vector<Vec3> points(static_cast<size_t>(walks) * length);
  for (int n = 0; n < length; ++n)
    for (int w = 0; w < walks; ++w) {
      Vec3& r = start[w];
      r = n % 16 == 15 ? Vec3{x(rng), yz(rng), yz(rng)} : r + Vec3{step(rng), step(rng), step(rng)};
      points[static_cast<size_t>(n) * walks + w] = r;
    }
  const std::vector<FieldSample> cached = sample_walks_gpu(cpu, true, points, walks);
  const std::vector<FieldSample> plain = sample_walks_gpu(cpu, false, points, walks);
  long long mismatches = 0, inside = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    inside += plain[i].inside_domain;
    mismatches += std::memcmp(&cached[i].e_field_V_m, &plain[i].e_field_V_m, sizeof(Vec3)) != 0 ||
                  std::memcmp(&cached[i].potential_V, &plain[i].potential_V, sizeof(double)) != 0 ||
                  cached[i].inside_domain != plain[i].inside_domain;
  }
  CHECK(mismatches == 0);
  CHECK(inside > static_cast<long long>(points.size()) / 4);  // most walks sample the field
}

TEST_CASE("GPU propagation through the texture matches the CPU grid path", "[gpu]") {
  const FieldData field = study_like_field(true);
  DynamicsModel model{};
  const double n = 2.0 * constants::kPi / (365.25 * constants::kSecondsPerDay);
  model.frame = {FrameModelKind::kClohessyWiltshire,
                 {constants::kAstronomicalUnit_m, 0.0, n,
                  n * n * std::pow(constants::kAstronomicalUnit_m, 3), 0.0}};
  model.gravity = {GravityModelKind::kPointMass, 0.0017, {}};
  model.srp = {true, 5.4e-8, ShadowModelKind::kNone, 14.0};
  model.charge_to_mass_C_kg = -2e-6;
  const PropagationSettings settings{
      IntegratorKind::kRk4,     5.0, 3600.0, 1e-10, 1e-12, 1e-6, 3600.0, 100000000LL,
      {14.0, 500.0, 1e-6, true}};
  std::vector<TranslationalState> states;
  for (int i = 0; i < 512; ++i)
    states.push_back(
        make_translational_state({-40.0 + 0.01 * i, 0.5 * (i % 13) - 3.0, 1.0}, {0.0, 0.0, 0.0}));
  const auto gpu =
      propagate_batch_gpu(model, field.view(), TextureMode::kPrecise, settings, states);
  const TranslationalRhs<GridField> rhs{model, field.view()};
  for (size_t i = 0; i < states.size(); ++i) {
    NullObserver observer;
    const auto cpu = propagate(rhs, settings, states[i], observer);
    INFO("sample " << i);
    REQUIRE(static_cast<int>(gpu[i].outcome) == static_cast<int>(cpu.outcome));
    const double difference = norm(position_m(gpu[i].final_state) - position_m(cpu.final_state));
    CHECK(difference < 1e-9 * norm(position_m(cpu.final_state)));
  }
}

}  // namespace
}  // namespace eglider
