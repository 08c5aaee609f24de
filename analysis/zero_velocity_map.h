#pragma once
// Zero-velocity maps: U (study eq. 37) on a plane grid of RIC positions, with the body's interior
// and the gridded field's outside flagged, and the equilibria lying in the plane marked with
// their Jacobi value. Convention: C = |v|^2 + 2U; motion is confined to 2U <= C, so the
// zero-velocity curve of a given C is the contour 2U = C.
#include <array>
#include <string>
#include <vector>

#include "analysis/analysis_model.h"
#include "analysis/equilibria.h"
#include "host/model/campaign_settings.h"
#include "kernels/gpu/potential_map.h"

namespace eglider {

enum class MapPlane { kXY, kXZ, kYZ };

// "xy", "xz", "yz"; map_plane_of returns false for anything else.
const char* map_plane_name(MapPlane plane);
bool map_plane_of(const std::string& name, MapPlane* plane);
// xy: columns x, rows y, z = offset; xz: x, z, y = offset; yz: y, z, x = offset.
MapPlaneAxes map_plane_axes(MapPlane plane, double offset_m);
const char* ric_axis_name(int axis);  // "x", "y", "z"

constexpr int kMinMapResolution = 2;
constexpr int kMaxMapResolution = 16384;

struct ZeroVelocityMapSettings {
  MapPlane plane = MapPlane::kXY;
  double offset_m = 0.0;           // the third RIC coordinate
  std::array<double, 4> extent_m;  // a0, a1, b0, b1 along the plane's column and row axes
  int columns = 512;               // pixels along axis0, the first at a0, the last at a1
  int rows = 512;                  // pixels along axis1
  BackendChoice backend = BackendChoice::kAuto;
  int threads = 0;  // CPU backend; 0: all cores
};

// The field domain's extent in the plane's axes (default_analysis_region_m): the gridded field's
// RIC box, or +-300 m without a gridded field.
std::array<double, 4> default_map_extent_m(const AnalysisModel& model, MapPlane plane);

// InputError naming --resolution or --extent when the grid is out of range or empty.
void validate_map_settings(const ZeroVelocityMapSettings& settings);

struct MapEquilibrium {
  Equilibrium equilibrium;
  double jacobi_C_m2_s2;  // 2U there: the zero-velocity curve through it is the contour 2U = C
};

struct ZeroVelocityMap {
  MapPlane plane;
  MapPlaneAxes axes;
  std::array<double, 4> extent_m;
  double charge_to_mass_C_kg;
  std::vector<double> axis0_m;          // column coordinates (columns values)
  std::vector<double> axis1_m;          // row coordinates (rows values)
  std::vector<double> potential_m2_s2;  // [row][column]; NaN inside the body
  std::vector<unsigned char> flags;     // MapPixelFlag, [row][column]
  double min_potential_m2_s2;           // over the pixels outside the body (NaN if none)
  double max_potential_m2_s2;
  std::string gravity;                     // AnalysisModel::gravity
  std::string backend;                     // "cpu" or "gpu"
  std::string device;                      // the GPU's name, or "CPU, N threads"
  double runtime_s;                        // the whole map evaluation, transfers included
  double gpu_kernel_ms;                    // the GPU kernel alone (CUDA events); 0 on the CPU
  std::vector<MapEquilibrium> equilibria;  // filled by mark_equilibria
  double equilibria_runtime_s = 0.0;

  int columns() const { return static_cast<int>(axis0_m.size()); }
  int rows() const { return static_cast<int>(axis1_m.size()); }
};

// U at every pixel, on the chosen backend (auto: the GPU when this build has one and a device is
// present). The CPU result does not depend on the thread count. InputError for bad settings or
// --backend gpu without a device.
ZeroVelocityMap compute_zero_velocity_map(const AnalysisModel& model, double charge_to_mass_C_kg,
                                          const ZeroVelocityMapSettings& settings);

// find_equilibria over the map's box, widened by one pixel on each side of the plane; keeps the
// equilibria within half a pixel of the plane.
void mark_equilibria(const AnalysisModel& model, int threads, ZeroVelocityMap* map);

}  // namespace eglider
