#pragma once
// Shapes eglider generates itself (no fetched files): a triaxial ellipsoid and a two-lobed
// contact binary, as latitude-longitude meshes with vertices on the surface, and the OBJ writer.
#include <string>

#include "host/model/shape_mesh.h"

namespace eglider {

// rings: latitude bands (>= 2), segments: longitudes (>= 3); 2 segments (rings - 1) facets.
ShapeMesh ellipsoid_mesh(Vec3 semi_axes_m, int rings, int segments);

// Two ellipsoidal lobes on the x axis, centres at -separation/2 and +separation/2 before the
// solid's centroid is moved to the origin; the surface is where a ray from the midpoint between
// the lobes leaves the union of the two, so the lobes must overlap that point.
struct ContactBinaryShape {
  Vec3 lobe1_semi_axes_m;
  Vec3 lobe2_semi_axes_m;
  double separation_m;
};
ShapeMesh contact_binary_mesh(const ContactBinaryShape& shape, int rings, int segments);

// Wavefront OBJ, metres, 1-based indices; through a .partial file. Throws InputError when the
// file cannot be written.
void write_obj(const ShapeMesh& mesh, const std::string& path, const std::string& comment);

}  // namespace eglider
