#include "bench/bench_fields.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <thread>

#include "fields/field_loader.h"
#include "fields/synthetic/synthetic_registry.h"
#include "host/model/campaign_loader.h"
#include "host/model/model_factory.h"

namespace eglider::bench {

CampaignSettings default_campaign() {
  return parse_campaign_toml(default_campaign_toml(), "<built-in default>");
}

DynamicsModel default_model() {
  return make_dynamics_model(default_campaign());
}

Vec3 hover_point_m() {
  const auto& p = default_campaign().initial.position_m;
  return {p[0], p[1], p[2]};
}

UniformField balanced_uniform_field(const DynamicsModel& model) {
  const Vec3 r = hover_point_m();
  const Vec3 rest{0.0, 0.0, 0.0};
  const Vec3 a = force_acceleration_m_s2(model, NoField{}, 0.0, r) +
                 frame_acceleration(model.frame, 0.0, r, rest);
  return {{-a.x / model.charge_to_mass_C_kg, -a.y / model.charge_to_mass_C_kg,
           -a.z / model.charge_to_mass_C_kg}};
}

std::shared_ptr<const FieldData> study_field() {
  return make_campaign_field(default_campaign()).data;
}

std::shared_ptr<const FieldData> big_field(int nodes_per_axis) {
  const double spacing = 0.5;
  const double length = spacing * (nodes_per_axis - 1);
  // x from 14 m beyond the hover point on the sunlit side; y, z centred on the body.
  const double x0 = -70.0;
  const GridGeometry grid = full_domain_grid(
      {x0, x0 + length, -0.5 * length, 0.5 * length, -0.5 * length, 0.5 * length}, spacing);
  const CampaignSettings campaign = default_campaign();
  const auto model =
      make_synthetic_model(campaign.field.model, campaign.field.parameters, campaign.body.radius_m);
  auto field = std::make_shared<FieldData>();
  field->geometry = grid;
  const int nx = grid.nodes[0], ny = grid.nodes[1], nz = grid.nodes[2];
  field->nodes.resize(4 * static_cast<size_t>(field->node_count()));
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      for (int k = static_cast<int>(t); k < nz; k += static_cast<int>(threads))
        for (int j = 0; j < ny; ++j)
          for (int i = 0; i < nx; ++i) {
            // synthetic_grid.cpp's node_position: grid origin + index * spacing - body centre.
            const Vec3 r = grid.grid_origin_m +
                           Vec3{i * grid.spacing_m.x, j * grid.spacing_m.y, k * grid.spacing_m.z} -
                           grid.body_center_grid_m;
            const FieldPointValue v = model->evaluate(r);
            double* n =
                &field
                     ->nodes[4 * (i + static_cast<size_t>(nx) * (j + static_cast<size_t>(ny) * k))];
            n[0] = v.e_field_V_m.x;
            n[1] = v.e_field_V_m.y;
            n[2] = v.e_field_V_m.z;
            n[3] = v.potential_V;
          }
    });
  }
  for (std::thread& th : pool)
    th.join();
  field->metadata.source = "synthetic:" + model->name();
  field->metadata.synthetic = true;
  validate_field_data(*field, "bench big grid");
  return field;
}

Box domain_box_ric(const GridGeometry& g) {
  const Vec3 lo = g.grid_origin_m - g.body_center_grid_m;
  const Vec3 hi = lo + Vec3{g.spacing_m.x * (g.nodes[0] - 1), g.spacing_m.y * (g.nodes[1] - 1),
                            g.spacing_m.z * (g.nodes[2] - 1)};
  Box box{lo, hi};
  if (mirrors_y(g.symmetry))
    box.lo.y = -hi.y;
  if (mirrors_z(g.symmetry))
    box.lo.z = -hi.z;
  return box;
}

std::vector<TranslationalState> clustered_states(long long n, unsigned long long seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> position(0.0, 0.5), velocity(0.0, 1e-4);
  const Vec3 p0 = hover_point_m();
  std::vector<TranslationalState> states(static_cast<size_t>(n));
  for (auto& s : states) {
    const Vec3 r{p0.x + position(rng), p0.y + position(rng), p0.z + position(rng)};
    const Vec3 v{velocity(rng), velocity(rng), velocity(rng)};
    s = make_translational_state(r, v);
  }
  return states;
}

std::vector<TranslationalState> dispersed_states(long long n, const Box& box, double margin_m,
                                                 double min_radius_m, unsigned long long seed,
                                                 double speed_m_s) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(box.lo.x + margin_m, box.hi.x - margin_m),
      uy(box.lo.y + margin_m, box.hi.y - margin_m), uz(box.lo.z + margin_m, box.hi.z - margin_m);
  std::normal_distribution<double> direction(0.0, 1.0);
  std::vector<TranslationalState> states(static_cast<size_t>(n));
  for (auto& s : states) {
    Vec3 r;
    do {
      r = {ux(rng), uy(rng), uz(rng)};
    } while (norm(r) < min_radius_m);
    Vec3 v{0.0, 0.0, 0.0};
    if (speed_m_s > 0.0) {
      const Vec3 d{direction(rng), direction(rng), direction(rng)};
      v = (speed_m_s / std::max(1e-12, norm(d))) * d;
    }
    s = make_translational_state(r, v);
  }
  return states;
}

std::vector<double> normal_qm(long long n, double nominal, double rel_sigma,
                              unsigned long long seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> d(1.0, rel_sigma);
  std::vector<double> qm(static_cast<size_t>(n));
  for (double& q : qm)
    q = nominal * d(rng);
  return qm;
}

std::vector<double> uniform_qm(long long n, double nominal, double low, double high,
                               unsigned long long seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> d(low, high);
  std::vector<double> qm(static_cast<size_t>(n));
  for (double& q : qm)
    q = nominal * d(rng);
  return qm;
}

}  // namespace eglider::bench
