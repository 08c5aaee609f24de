#pragma once
// The spherical-harmonic coefficients of a constant-density polyhedron (docs/gravity.md,
// "Coefficients of a shape model"), exact up to rounding: no sampling of the field, no fit.
#include "host/model/harmonic_coefficients.h"
#include "host/model/shape_mesh.h"

namespace eglider {

// Fully normalised C_nm, S_nm to `degree` (0 .. kMaxHarmonicDegree) about the origin and axes
// of the shape file, not its centre of mass: an offset centroid c shows as
// C_10, C_11, S_11 = (c_z, c_x, c_y) / (sqrt(3) R). R = reference_radius_m (> 0); GM is the
// caller's (> 0; the coefficients of a constant density do not depend on it). InputError when
// the coefficients overflow (R far below the shape's size at a high degree).
HarmonicCoefficientSet harmonics_from_shape(const PolyhedronData& shape, int degree,
                                            double reference_radius_m, double gm_m3_s2);

}  // namespace eglider
