#pragma once
// Shape-model files -> ShapeMesh (vertices in m). Formats, told apart by the file's extension:
//   .obj  Wavefront OBJ: "v x y z" and "f a b c" lines; facet indices as i, i/j, i/j/k or i//k,
//         1-based or negative (relative to the last vertex read); only triangles (a facet with
//         more vertices is refused: triangulate it first); vt, vn, vp, o, g, s, usemtl, mtllib
//         and comments are skipped, any other element is refused.
//   .tab  the vertex/facet lists of small-body shape archives, either as "v x y z" / "f i j k"
//         lines (1-based) or as two numeric blocks after a "NV NF" count line: NV lines
//         "index x y z" then NF lines "index i j k" (1-based, indices in order).
// Every problem is an InputError naming file:line.
#include <string>

#include "host/model/campaign_settings.h"
#include "host/model/shape_mesh.h"

namespace eglider {

inline constexpr long long kMaxShapeFileBytes = 256LL << 20;
inline constexpr long long kMaxShapeElements = 4000000;  // vertices and facets each

ShapeMesh read_shape_file(const std::string& path, ShapeUnits units);

}  // namespace eglider
