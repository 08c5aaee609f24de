#include "analysis/zero_velocity_map.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include <fmt/format.h>

#include "host/base/errors.h"
#include "host/engine/backend_choice.h"
#include "host/engine/cpu_backend.h"

namespace eglider {
namespace {

double pixel_spacing_m(double low, double high, int pixels) {
  return (high - low) / (pixels - 1);
}

// Node coordinates low .. high inclusive; the last one is exactly `high`.
std::vector<double> axis_coordinates_m(double low, double high, int pixels) {
  std::vector<double> axis(pixels);
  const double h = pixel_spacing_m(low, high, pixels);
  for (int i = 0; i < pixels; ++i)
    axis[i] = low + i * h;
  axis.back() = high;
  return axis;
}

// Rows are dealt out round-robin; each pixel is a pure function of its position, so the map is
// the same whatever the thread count.
template <class Field>
void evaluate_rows_cpu(const DynamicsModel& dynamics, const Field& field, double impact_radius_m,
                       double spacecraft_radius_m, int threads, ZeroVelocityMap* map) {
  const int columns = map->columns(), rows = map->rows();
  auto work = [&](int first) {
    for (int j = first; j < rows; j += threads)
      for (int i = 0; i < columns; ++i) {
        const MapPixel p =
            potential_map_pixel(dynamics, field, impact_radius_m, spacecraft_radius_m,
                                plane_point_m(map->axes, map->axis0_m[i], map->axis1_m[j]));
        const size_t index = static_cast<size_t>(j) * columns + i;
        map->potential_m2_s2[index] = p.potential_m2_s2;
        map->flags[index] = p.flag;
      }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
    pool.emplace_back(work, t);
  work(0);
  for (std::thread& thread : pool)
    thread.join();
}

void evaluate_gpu(const AnalysisModel& model, const DynamicsModel& dynamics, ZeroVelocityMap* map) {
#ifdef EGLIDER_HAVE_CUDA
  GpuPotentialMap gpu = std::visit(
      [&](const auto& field) {
        return potential_map_gpu(dynamics, field, impact_radius_m(model), map->axes, map->axis0_m,
                                 map->axis1_m);
      },
      model.field.sampler);
  map->potential_m2_s2 = std::move(gpu.potential_m2_s2);
  map->flags = std::move(gpu.flags);
  map->gpu_kernel_ms = gpu.kernel_ms;
#else
  (void)model;
  (void)dynamics;
  (void)map;  // use_gpu_backend never chooses the GPU in a build without one
#endif
}

void set_potential_range(ZeroVelocityMap* map) {
  double low = INFINITY, high = -INFINITY;
  for (double u : map->potential_m2_s2)
    if (!std::isnan(u)) {
      low = std::min(low, u);
      high = std::max(high, u);
    }
  const bool any = low <= high;
  map->min_potential_m2_s2 = any ? low : NAN;
  map->max_potential_m2_s2 = any ? high : NAN;
}

}  // namespace

const char* map_plane_name(MapPlane plane) {
  switch (plane) {
    case MapPlane::kXZ:
      return "xz";
    case MapPlane::kYZ:
      return "yz";
    case MapPlane::kXY:
    default:
      return "xy";
  }
}

bool map_plane_of(const std::string& name, MapPlane* plane) {
  for (MapPlane p : {MapPlane::kXY, MapPlane::kXZ, MapPlane::kYZ})
    if (name == map_plane_name(p)) {
      *plane = p;
      return true;
    }
  return false;
}

MapPlaneAxes map_plane_axes(MapPlane plane, double offset_m) {
  switch (plane) {
    case MapPlane::kXZ:
      return {0, 2, 1, offset_m};
    case MapPlane::kYZ:
      return {1, 2, 0, offset_m};
    case MapPlane::kXY:
    default:
      return {0, 1, 2, offset_m};
  }
}

const char* ric_axis_name(int axis) {
  static const char* const names[3] = {"x", "y", "z"};
  return names[axis];
}

std::array<double, 4> default_map_extent_m(const AnalysisModel& model, MapPlane plane) {
  const std::array<double, 6> region = default_analysis_region_m(model);
  const MapPlaneAxes axes = map_plane_axes(plane, 0.0);
  return {region[2 * axes.axis0], region[2 * axes.axis0 + 1], region[2 * axes.axis1],
          region[2 * axes.axis1 + 1]};
}

void validate_map_settings(const ZeroVelocityMapSettings& s) {
  for (int pixels : {s.columns, s.rows})
    if (pixels < kMinMapResolution || pixels > kMaxMapResolution)
      throw InputError(
          fmt::format("--resolution {},{}: each of NX, NY must be a whole number from {} to {}",
                      s.columns, s.rows, kMinMapResolution, kMaxMapResolution));
  const auto& e = s.extent_m;
  const bool finite = std::all_of(e.begin(), e.end(), [](double v) { return std::isfinite(v); });
  if (!finite || !(e[0] < e[1]) || !(e[2] < e[3]))
    throw InputError(fmt::format(
        "--extent {},{},{},{}: need finite X0 < X1 and Y0 < Y1 (RIC metres along the plane's two "
        "axes)",
        e[0], e[1], e[2], e[3]));
  if (!std::isfinite(s.offset_m))
    throw InputError(fmt::format("--offset {}: must be a finite number of metres", s.offset_m));
}

ZeroVelocityMap compute_zero_velocity_map(const AnalysisModel& model, double charge_to_mass_C_kg,
                                          const ZeroVelocityMapSettings& settings) {
  validate_map_settings(settings);
  ZeroVelocityMap map{};
  map.plane = settings.plane;
  map.axes = map_plane_axes(settings.plane, settings.offset_m);
  map.extent_m = settings.extent_m;
  map.charge_to_mass_C_kg = charge_to_mass_C_kg;
  const auto& e = settings.extent_m;
  map.axis0_m = axis_coordinates_m(e[0], e[1], settings.columns);
  map.axis1_m = axis_coordinates_m(e[2], e[3], settings.rows);
  const DynamicsModel dynamics = with_charge_to_mass(model.dynamics, charge_to_mass_C_kg);

  map.gravity = model.gravity;
  std::string gpu_name;
  // The GPU map kernel is compiled for the point mass only (no harmonics or polyhedron in device
  // memory): other models are mapped on the CPU.
  const bool point_mass = model.dynamics.gravity.kind == GravityModelKind::kPointMass;
  if (!point_mass && settings.backend == BackendChoice::kGpu)
    throw InputError(
        "--backend gpu: the GPU zero-velocity map supports point-mass gravity only "
        "(body.gravity = \"point\"); use --backend cpu or auto");
  const bool gpu = point_mass && use_gpu_backend(settings.backend, &gpu_name);
  const auto start = std::chrono::steady_clock::now();
  if (gpu) {
    evaluate_gpu(model, dynamics, &map);
    map.backend = "gpu";
    map.device = gpu_name;
  } else {
    const size_t pixels = static_cast<size_t>(settings.columns) * settings.rows;
    map.potential_m2_s2.resize(pixels);
    map.flags.resize(pixels);
    const int threads =
        std::min(settings.threads > 0 ? settings.threads : default_cpu_threads(), settings.rows);
    std::visit(
        [&](const auto& field) {
          evaluate_rows_cpu(dynamics, field, impact_radius_m(model), model.spacecraft_radius_m,
                            threads, &map);
        },
        model.field.sampler);
    map.backend = "cpu";
    map.device = fmt::format("CPU, {} threads", threads);
  }
  map.runtime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  set_potential_range(&map);
  return map;
}

void mark_equilibria(const AnalysisModel& model, int threads, ZeroVelocityMap* map) {
  const auto& e = map->extent_m;
  const double h0 = pixel_spacing_m(e[0], e[1], map->columns());
  const double h1 = pixel_spacing_m(e[2], e[3], map->rows());
  const MapPlaneAxes& axes = map->axes;
  EquilibriumSearchSettings search;
  search.threads = threads;
  search.region_m[2 * axes.axis0] = e[0];
  search.region_m[2 * axes.axis0 + 1] = e[1];
  search.region_m[2 * axes.axis1] = e[2];
  search.region_m[2 * axes.axis1 + 1] = e[3];
  search.region_m[2 * axes.normal_axis] = axes.offset_m - std::max(h0, h1);
  search.region_m[2 * axes.normal_axis + 1] = axes.offset_m + std::max(h0, h1);

  const auto start = std::chrono::steady_clock::now();
  const std::vector<Equilibrium> found = find_equilibria(model, map->charge_to_mass_C_kg, search);
  map->equilibria.clear();
  const double half_pixel_m = 0.5 * std::min(h0, h1);
  for (const Equilibrium& q : found) {
    const double c[3] = {q.position_m.x, q.position_m.y, q.position_m.z};
    if (std::abs(c[axes.normal_axis] - axes.offset_m) < half_pixel_m)
      map->equilibria.push_back({q, 2.0 * q.potential_m2_s2});
  }
  map->equilibria_runtime_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace eglider
