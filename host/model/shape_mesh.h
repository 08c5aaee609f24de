#pragma once
// A triangulated shape model on the host: the mesh as read (vertices in m, facets as vertex
// indices, each with the file line it came from) and the polyhedron built from it (validated,
// with the facet normals and edge dyads the gravity kernels read). PolyhedronModel views point
// into a PolyhedronData, which must outlive them.
#include <array>
#include <string>
#include <vector>

#include "kernels/physics/polyhedron.h"

namespace eglider {

struct ShapeMesh {
  std::string source;  // the file, for messages
  std::vector<Vec3> vertices_m;
  std::vector<std::array<int, 3>> facets;  // 0-based vertex indices
  std::vector<long long> facet_lines;      // file line of each facet
};

struct PolyhedronData {
  std::string source;
  std::vector<Vec3> vertices_m;
  std::vector<PolyhedronFacet> facets;
  std::vector<PolyhedronEdge> edges;
  double volume_m3;
  Vec3 centroid_m;           // of the constant-density solid
  double bounding_radius_m;  // largest |vertex| from the origin
};

// Refuses (InputError, one line naming the file, the facet's line and the problem) a mesh that is
// not a closed, consistently oriented 2-manifold with outward normals and no degenerate facets.
PolyhedronData build_polyhedron(const ShapeMesh& mesh);

PolyhedronModel polyhedron_view(const PolyhedronData& data, double density_kg_m3);

}  // namespace eglider
