#include "fields/tricubic_nodes.h"

#include <array>
#include <cstddef>

namespace eglider {
namespace {

using NodeArray = std::vector<double>;

struct Layout {
  int n[3];
  std::size_t stride[3];
  std::size_t index(int i, int j, int k) const { return i + stride[1] * j + stride[2] * k; }
};

// d f / dt along `axis` at every node, in cell units. Only quantities even across a mirror plane
// are differenced along a mirrored axis, so their derivative on the plane is 0.
NodeArray difference(const NodeArray& f, const Layout& l, int axis, bool mirrored) {
  NodeArray out(f.size());
  const int n = l.n[axis];
  const std::size_t s = l.stride[axis];
  for (int k = 0; k < l.n[2]; ++k)
    for (int j = 0; j < l.n[1]; ++j)
      for (int i = 0; i < l.n[0]; ++i) {
        const int at = axis == 0 ? i : (axis == 1 ? j : k);
        const std::size_t c = l.index(i, j, k);
        double d;
        if (at == 0 && mirrored)
          d = 0.0;
        else if (at > 0 && at < n - 1)
          d = 0.5 * (f[c + s] - f[c - s]);
        else if (n == 2)
          d = at == 0 ? f[c + s] - f[c] : f[c] - f[c - s];
        else if (at == 0)
          d = 0.5 * (-3.0 * f[c] + 4.0 * f[c + s] - f[c + 2 * s]);
        else
          d = 0.5 * (3.0 * f[c] - 4.0 * f[c - s] + f[c - 2 * s]);
        out[c] = d;
      }
  return out;
}

NodeArray mean(const NodeArray& a, const NodeArray& b) {
  NodeArray out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    out[i] = 0.5 * (a[i] + b[i]);
  return out;
}

}  // namespace

TricubicNodes make_tricubic_nodes(const FieldData& field) {
  const GridGeometry& g = field.geometry;
  const Layout l{
      {g.nodes[0], g.nodes[1], g.nodes[2]},
      {1, static_cast<std::size_t>(g.nodes[0]), static_cast<std::size_t>(g.nodes[0]) * g.nodes[1]}};
  const std::size_t count = static_cast<std::size_t>(field.node_count());
  const bool mirror[3] = {false, mirrors_y(g.symmetry), mirrors_z(g.symmetry)};
  const double h[3] = {g.spacing_m.x, g.spacing_m.y, g.spacing_m.z};
  // phi and its first derivatives in cell units; -E_y (-E_z) is odd across its plane: 0 there.
  std::array<NodeArray, 4> first{NodeArray(count), NodeArray(count), NodeArray(count),
                                 NodeArray(count)};
  for (int k = 0; k < l.n[2]; ++k)
    for (int j = 0; j < l.n[1]; ++j)
      for (int i = 0; i < l.n[0]; ++i) {
        const std::size_t c = l.index(i, j, k);
        const double* node = &field.nodes[4 * c];
        first[0][c] = node[3];
        first[1][c] = -node[0] * h[0];
        first[2][c] = mirror[1] && j == 0 ? 0.0 : -node[1] * h[1];
        first[3][c] = mirror[2] && k == 0 ? 0.0 : -node[2] * h[2];
      }
  const NodeArray& gx = first[1];
  const NodeArray& gy = first[2];
  const NodeArray& gz = first[3];
  const NodeArray gxy = mean(difference(gx, l, 1, mirror[1]), difference(gy, l, 0, false));
  const NodeArray gxz = mean(difference(gx, l, 2, mirror[2]), difference(gz, l, 0, false));
  const NodeArray gyz = mean(difference(gy, l, 2, mirror[2]), difference(gz, l, 1, mirror[1]));
  const NodeArray from_xy = difference(gxy, l, 2, mirror[2]);
  const NodeArray from_xz = difference(gxz, l, 1, mirror[1]);
  const NodeArray from_yz = difference(gyz, l, 0, false);
  TricubicNodes out;
  out.geometry = g;
  out.values.resize(static_cast<std::size_t>(tricubic_value_count(g)));
  for (std::size_t c = 0; c < count; ++c) {
    double* v = &out.values[kTricubicNodeValues * c];
    v[0] = first[0][c];
    v[1] = gx[c];
    v[2] = gy[c];
    v[3] = gxy[c];
    v[4] = gz[c];
    v[5] = gxz[c];
    v[6] = gyz[c];
    v[7] = (from_xy[c] + from_xz[c] + from_yz[c]) / 3.0;
  }
  return out;
}

}  // namespace eglider
