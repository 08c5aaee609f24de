// The cell cache of the GPU kernels' gridded field (kernels/fields/cell_cache.h), on the CPU
// over the same fetches: every sample bit-identical to trilinear_sample, with float corners as
// on the texture and FP64 ones as in memory, and a fetch only when the cell changes.
#include <catch2/catch.hpp>

#include <cstring>
#include <random>

#include "fields/field_data.h"
#include "kernels/fields/cell_cache.h"

namespace eglider {
namespace {

// Node values with no structure (so a wrong corner or weight shows), on a quarter domain
// mirrored in y and z, as the study grid is.
FieldData random_field(bool float_representable) {
  FieldData field;
  GridGeometry& g = field.geometry;
  g.nodes[0] = 12;
  g.nodes[1] = 7;
  g.nodes[2] = 6;
  g.spacing_m = {1.4, 1.4, 1.4};
  g.grid_origin_m = {0.0, 0.0, 0.0};
  g.body_center_grid_m = {8.4, 0.0, 0.0};
  g.symmetry = FieldSymmetry::kQuarterYZ;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> value(-50.0, 50.0);
  field.nodes.resize(4ull * g.nodes[0] * g.nodes[1] * g.nodes[2]);
  for (double& v : field.nodes)
    v = float_representable ? static_cast<float>(value(rng)) : value(rng);
  return field;
}

// The texture's fetch: node values through float, as DeviceTexture stores them.
struct FloatFetch {
  GridNodeFetch nodes;
  NodeValue operator()(int i, int j, int k) const {
    const NodeValue n = nodes(i, j, k);
    return {static_cast<float>(n.e_x), static_cast<float>(n.e_y), static_cast<float>(n.e_z),
            static_cast<float>(n.phi)};
  }
};

bool same_bits(const FieldSample& a, const FieldSample& b) {
  return std::memcmp(&a.e_field_V_m, &b.e_field_V_m, sizeof(Vec3)) == 0 &&
         std::memcmp(&a.potential_V, &b.potential_V, sizeof(double)) == 0 &&
         a.inside_domain == b.inside_domain;
}

template <class Fetch, class Stored>
void check_against_trilinear(const GridGeometry& g, const Fetch& fetch) {
  CellCache<Fetch, Stored> cache;
  std::mt19937_64 rng(7);
  // A random walk of small steps with jumps, across mirror planes and out of the domain.
  std::normal_distribution<double> step(0.0, 0.3);
  std::uniform_real_distribution<double> jump(-20.0, 20.0);
  Vec3 r{-2.0, 0.5, -0.5};
  int mismatches = 0;
  for (int n = 0; n < 20000; ++n) {
    if (n % 500 == 0)
      r = {jump(rng), jump(rng) * 0.5, jump(rng) * 0.5};
    r = r + Vec3{step(rng), step(rng), step(rng)};
    if (!same_bits(cache.sample(g, fetch, r), trilinear_sample(g, fetch, r)))
      ++mismatches;
  }
  CHECK(mismatches == 0);
}

TEST_CASE("The cell cache samples bit-identically to trilinear_sample", "[fields]") {
  SECTION("FP64 nodes, FP64 corners (the CPU's GridField)") {
    const FieldData field = random_field(false);
    check_against_trilinear<GridNodeFetch, double>(field.geometry, field.view().fetch());
  }
  SECTION("float corners from a float fetch (the GPU's texture)") {
    const FieldData field = random_field(false);
    check_against_trilinear<FloatFetch, float>(field.geometry, FloatFetch{field.view().fetch()});
  }
}

TEST_CASE("The cell cache fetches only when the cell changes", "[fields]") {
  const FieldData field = random_field(true);
  const GridGeometry& g = field.geometry;
  CellCache<GridNodeFetch, float> cache;
  const GridNodeFetch fetch = field.view().fetch();
  // 1000 points inside one cell (x in node cell 2, y and z in the first cell): one fetch.
  for (int n = 0; n < 1000; ++n) {
    const double u = n / 1000.0;
    cache.sample(g, fetch, {-8.4 + 2.8 + 0.1 + 1.2 * u, 0.2 + 1.0 * u, -0.3 - 1.0 * u});
  }
  CHECK(cache.loads() == 1);
  // Mirror images of one point share the cell: no new fetch.
  cache.sample(g, fetch, {-5.0, 0.7, 0.7});
  const int after_first = cache.loads();
  cache.sample(g, fetch, {-5.0, -0.7, 0.7});
  cache.sample(g, fetch, {-5.0, 0.7, -0.7});
  CHECK(cache.loads() == after_first);
  // Along x through 3 cells of 1.4 m: 3 fetches.
  CellCache<GridNodeFetch, float> walk;
  for (int n = 0; n < 300; ++n)
    walk.sample(g, fetch, {-8.4 + 0.05 + 4.1 * n / 300.0, 0.5, 0.5});
  CHECK(walk.loads() == 3);
  // Outside the domain: no fetch, and inside_domain false.
  CellCache<GridNodeFetch, float> outside;
  CHECK_FALSE(outside.sample(g, fetch, {100.0, 0.0, 0.0}).inside_domain);
  CHECK(outside.loads() == 0);
}

}  // namespace
}  // namespace eglider
