#pragma once
// Trilinear sampling that keeps the 8 corner values of the last cell it sampled and fetches
// again only when a point falls in another cell. A hovering sample moves millimetres per step
// through cells of metres, so nearly every stage of every step reuses the cell: on the GPU this
// replaces 8 texture fetches per right-hand side with a compare. The weights and the
// accumulation are trilinear_sample's, in the same order, so the value is bit-identical to it.
#include "kernels/fields/trilinear.h"
#include "kernels/physics/hd.h"

namespace eglider {

// `Stored` is the corner value type: float for texture fetches (the texels are float, so
// nothing is lost), double for FP64 nodes.
template <class Fetch, class Stored>
class CellCache {
 public:
  EGLIDER_HD FieldSample sample(const GridGeometry& g, const Fetch& fetch, Vec3 r) {
    const MirroredPoint m = mirror_into_domain(g, r);
    const GridCell cell = locate_cell(g, m.r_ric_m);
    if (!cell.inside)
      return {{0.0, 0.0, 0.0}, 0.0, false};
    if (cell.i != i_ || cell.j != j_ || cell.k != k_)
      load(fetch, cell);
    double value[4] = {0, 0, 0, 0};
    for (int c = 0; c < 8; ++c) {
      const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
      const double w = (di ? cell.fx : 1.0 - cell.fx) * (dj ? cell.fy : 1.0 - cell.fy) *
                       (dk ? cell.fz : 1.0 - cell.fz);
      detail::accumulate(value, w, {corner_[c][0], corner_[c][1], corner_[c][2], corner_[c][3]});
    }
    return {{value[0], m.sign_y * value[1], m.sign_z * value[2]}, value[3], true};
  }

  // How many cells were fetched so far (a statistic for tests and benchmarks).
  EGLIDER_HD int loads() const { return loads_; }

 private:
  EGLIDER_HD void load(const Fetch& fetch, const GridCell& cell) {
    for (int c = 0; c < 8; ++c) {
      const NodeValue n = fetch(cell.i + (c & 1), cell.j + ((c >> 1) & 1), cell.k + ((c >> 2) & 1));
      corner_[c][0] = static_cast<Stored>(n.e_x);
      corner_[c][1] = static_cast<Stored>(n.e_y);
      corner_[c][2] = static_cast<Stored>(n.e_z);
      corner_[c][3] = static_cast<Stored>(n.phi);
    }
    i_ = cell.i;
    j_ = cell.j;
    k_ = cell.k;
    ++loads_;
  }

  int i_ = -1, j_ = -1, k_ = -1;  // the cached cell's lower corner; -1: none yet
  int loads_ = 0;
  Stored corner_[8][4] = {};
};

}  // namespace eglider
