#include "host/model/shape_generate.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "host/base/atomic_file.h"
#include "host/base/errors.h"
#include "kernels/physics/constants.h"

namespace eglider {

namespace {

// Vertex 0 is the north pole (+z), then rings - 1 rings of `segments` vertices from north to
// south, then the south pole. radius(d) places the vertex in the unit direction d.
template <class Radius>
ShapeMesh latitude_longitude_mesh(int rings, int segments, const Radius& radius) {
  if (rings < 2 || segments < 3)
    throw InputError(fmt::format("shape mesh needs rings >= 2 and segments >= 3 (got {} and {})",
                                 rings, segments));
  ShapeMesh mesh{"generated", {}, {}, {}};
  const auto place = [&](Vec3 d) { mesh.vertices_m.push_back(radius(d) * d); };
  place({0.0, 0.0, 1.0});
  for (int i = 1; i < rings; ++i) {
    const double theta = constants::kPi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double phi = 2.0 * constants::kPi * j / segments;
      place({std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)});
    }
  }
  place({0.0, 0.0, -1.0});
  const int south = static_cast<int>(mesh.vertices_m.size()) - 1;
  const auto ring = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  // Counterclockwise seen from outside: longitude grows eastward, latitude rings run south.
  for (int j = 0; j < segments; ++j)
    mesh.facets.push_back({0, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      mesh.facets.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      mesh.facets.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  for (int j = 0; j < segments; ++j)
    mesh.facets.push_back({ring(rings - 1, j), south, ring(rings - 1, j + 1)});
  mesh.facet_lines.assign(mesh.facets.size(), 0);
  return mesh;
}

// Distance along the unit ray d from the origin to where it leaves the ellipsoid of semi-axes a
// centred at c (the origin inside it): the larger root of |(t d - c) / a|^2 = 1.
double ray_exit_m(Vec3 d, Vec3 c, Vec3 a) {
  const Vec3 da{d.x / a.x, d.y / a.y, d.z / a.z}, ca{c.x / a.x, c.y / a.y, c.z / a.z};
  const double alpha = dot(da, da), beta = dot(da, ca), gamma = dot(ca, ca) - 1.0;
  return (beta + std::sqrt(beta * beta - alpha * gamma)) / alpha;
}

}  // namespace

ShapeMesh ellipsoid_mesh(Vec3 semi_axes_m, int rings, int segments) {
  ShapeMesh mesh = latitude_longitude_mesh(rings, segments, [](Vec3) { return 1.0; });
  for (Vec3& v : mesh.vertices_m)
    v = {semi_axes_m.x * v.x, semi_axes_m.y * v.y, semi_axes_m.z * v.z};
  return mesh;
}

ShapeMesh contact_binary_mesh(const ContactBinaryShape& s, int rings, int segments) {
  const Vec3 c1{-0.5 * s.separation_m, 0.0, 0.0}, c2{0.5 * s.separation_m, 0.0, 0.0};
  if (!(s.lobe1_semi_axes_m.x > 0.5 * s.separation_m &&
        s.lobe2_semi_axes_m.x > 0.5 * s.separation_m))
    throw InputError(
        fmt::format("contact binary: each lobe's x semi-axis must exceed half the "
                    "separation ({} m) so that the lobes touch",
                    0.5 * s.separation_m));
  // Poles on the x axis (the long axis), so that the neck falls between two rings, not on a pole.
  ShapeMesh mesh = latitude_longitude_mesh(rings, segments, [&](Vec3 d) {
    const Vec3 along_x{d.z, d.x, d.y};
    return std::max(ray_exit_m(along_x, c1, s.lobe1_semi_axes_m),
                    ray_exit_m(along_x, c2, s.lobe2_semi_axes_m));
  });
  // (x, y, z) -> (z, x, y) is a rotation, so the facets stay outward.
  for (Vec3& v : mesh.vertices_m)
    v = {v.z, v.x, v.y};
  // Centroid of the constant-density solid to the origin: the far field is then a point mass plus
  // a quadrupole.
  double volume = 0.0;
  Vec3 moment{0.0, 0.0, 0.0};
  for (const auto& f : mesh.facets) {
    const Vec3 a = mesh.vertices_m[f[0]], b = mesh.vertices_m[f[1]], c = mesh.vertices_m[f[2]];
    const double v6 = dot(a, cross(b, c));
    volume += v6 / 6.0;
    moment += (v6 / 24.0) * (a + b + c);
  }
  const Vec3 centroid = (1.0 / volume) * moment;
  for (Vec3& v : mesh.vertices_m)
    v = v - centroid;
  return mesh;
}

void write_obj(const ShapeMesh& mesh, const std::string& path, const std::string& comment) {
  AtomicFile file(path);
  std::ostream& out = file.stream();
  out << "# " << comment << "\n# units: m; " << mesh.vertices_m.size() << " vertices, "
      << mesh.facets.size() << " facets, counterclockwise seen from outside\n";
  for (const Vec3& v : mesh.vertices_m)
    out << fmt::format("v {:.17g} {:.17g} {:.17g}\n", v.x, v.y, v.z);
  for (const auto& f : mesh.facets)
    out << fmt::format("f {} {} {}\n", f[0] + 1, f[1] + 1, f[2] + 1);
  file.commit();
}

}  // namespace eglider
