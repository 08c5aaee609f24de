#include "host/model/shape_mesh.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include <fmt/format.h>

#include "host/base/errors.h"
#include "kernels/physics/constants.h"

namespace eglider {

namespace {

[[noreturn]] void fail(const ShapeMesh& mesh, size_t facet, const std::string& what) {
  throw InputError(fmt::format("{}:{}: {}", mesh.source, mesh.facet_lines[facet], what));
}

// A facet is degenerate when its area is below 1e-12 of the squared size of the mesh: its normal
// would be rounding noise.
void check_facets(const ShapeMesh& mesh, double size_m) {
  const int nv = static_cast<int>(mesh.vertices_m.size());
  for (size_t f = 0; f < mesh.facets.size(); ++f) {
    const auto& v = mesh.facets[f];
    for (int k = 0; k < 3; ++k)
      if (v[k] < 0 || v[k] >= nv)
        fail(mesh, f,
             fmt::format("facet vertex {} out of range (the file has {} vertices)", v[k] + 1, nv));
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2])
      fail(mesh, f, "degenerate facet: a vertex repeats");
    const Vec3 n = cross(mesh.vertices_m[v[1]] - mesh.vertices_m[v[0]],
                         mesh.vertices_m[v[2]] - mesh.vertices_m[v[0]]);
    if (0.5 * norm(n) <= 1e-12 * size_m * size_m)
      fail(mesh, f, "degenerate facet: zero area (collinear vertices)");
  }
}

}  // namespace

PolyhedronData build_polyhedron(const ShapeMesh& mesh) {
  if (mesh.vertices_m.size() < 4 || mesh.facets.size() < 4)
    throw InputError(
        fmt::format("{}: a closed shape needs at least 4 vertices and 4 facets (got "
                    "{} vertices, {} facets)",
                    mesh.source, mesh.vertices_m.size(), mesh.facets.size()));
  double size_m = 0.0;
  for (const Vec3& v : mesh.vertices_m)
    size_m = std::max(size_m, norm(v - mesh.vertices_m[0]));
  check_facets(mesh, size_m);

  // Closed and consistently oriented: every directed edge (i, j) appears in exactly one facet and
  // its reverse (j, i) in exactly one other.
  std::map<std::pair<int, int>, size_t> directed;
  for (size_t f = 0; f < mesh.facets.size(); ++f) {
    const auto& v = mesh.facets[f];
    for (int k = 0; k < 3; ++k) {
      const std::pair<int, int> e{v[k], v[(k + 1) % 3]};
      if (!directed.emplace(e, f).second)
        fail(mesh, f,
             fmt::format("edge {}-{} is used twice in the same direction (facets inconsistently "
                         "oriented, or more than two facets share the edge; first at line {})",
                         e.first + 1, e.second + 1, mesh.facet_lines[directed[e]]));
    }
  }
  PolyhedronData data;
  data.source = mesh.source;
  data.vertices_m = mesh.vertices_m;
  data.facets.reserve(mesh.facets.size());
  for (const auto& v : mesh.facets) {
    const Vec3 n = cross(mesh.vertices_m[v[1]] - mesh.vertices_m[v[0]],
                         mesh.vertices_m[v[2]] - mesh.vertices_m[v[0]]);
    data.facets.push_back({{v[0], v[1], v[2]}, (1.0 / norm(n)) * n});
  }
  data.edges.reserve(directed.size() / 2);
  for (const auto& [e, fa] : directed) {
    const auto twin = directed.find({e.second, e.first});
    if (twin == directed.end())
      fail(mesh, fa,
           fmt::format("edge {}-{} has no neighbouring facet: the surface is not closed",
                       e.first + 1, e.second + 1));
    if (e.first > e.second)
      continue;  // each undirected edge once, from the facet that runs it i -> j with i < j
    const Vec3 t0 = mesh.vertices_m[e.second] - mesh.vertices_m[e.first];
    const Vec3 t = (1.0 / norm(t0)) * t0;
    const Vec3 na = data.facets[fa].normal;
    const Vec3 nb = data.facets[twin->second].normal;
    // Outward in-plane edge normals: t x n_A for the facet that runs the edge along t, and
    // (-t) x n_B for its neighbour, which runs it backwards.
    const Vec3 ea = cross(t, na);
    const Vec3 eb = cross(-t, nb);
    const double a[3] = {na.x, na.y, na.z}, b[3] = {nb.x, nb.y, nb.z};
    const double p[3] = {ea.x, ea.y, ea.z}, q[3] = {eb.x, eb.y, eb.z};
    PolyhedronEdge edge{{e.first, e.second}, {}};
    const int rows[6] = {0, 0, 0, 1, 1, 2}, cols[6] = {0, 1, 2, 1, 2, 2};
    for (int k = 0; k < 6; ++k)
      edge.dyad[k] = a[rows[k]] * p[cols[k]] + b[rows[k]] * q[cols[k]];
    data.edges.push_back(edge);
  }

  // Volume and centroid from the tetrahedra (origin, facet): positive for outward facets.
  double volume = 0.0;
  Vec3 moment{0.0, 0.0, 0.0};
  for (const PolyhedronFacet& f : data.facets) {
    const Vec3 a = data.vertices_m[f.v[0]], b = data.vertices_m[f.v[1]],
               c = data.vertices_m[f.v[2]];
    const double v6 = dot(a, cross(b, c));
    volume += v6 / 6.0;
    moment += (v6 / 24.0) * (a + b + c);
  }
  if (!(volume > 0.0))
    throw InputError(fmt::format(
        "{}: the facets are oriented inward (enclosed volume {} m^3 is not > 0); list each "
        "facet's vertices counterclockwise seen from outside",
        mesh.source, volume));
  data.volume_m3 = volume;
  data.centroid_m = (1.0 / volume) * moment;
  data.bounding_radius_m = 0.0;
  for (const Vec3& v : data.vertices_m)
    data.bounding_radius_m = std::max(data.bounding_radius_m, norm(v));
  return data;
}

PolyhedronModel polyhedron_view(const PolyhedronData& data, double density_kg_m3) {
  return {data.vertices_m.data(),
          data.facets.data(),
          data.edges.data(),
          static_cast<int>(data.vertices_m.size()),
          static_cast<int>(data.facets.size()),
          static_cast<int>(data.edges.size()),
          constants::kGravitationalConstant_m3_kg_s2 * density_kg_m3};
}

}  // namespace eglider
