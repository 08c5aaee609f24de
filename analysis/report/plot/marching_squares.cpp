#include "analysis/report/plot/marching_squares.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <unordered_map>

namespace eglider::plot {
namespace {

enum Edge { kBottom, kRight, kTop, kLeft };

// The cell edge a segment ends on, named by its lower node and direction so that the two cells
// sharing an edge name it alike: key = 2 * node + (vertical ? 1 : 0).
using EdgeKey = std::int64_t;

struct KeyedSegment {
  EdgeKey a;
  EdgeKey b;
};

EdgeKey edge_key(const GridSamples& grid, int column, int row, Edge edge) {
  const auto node = [&](int c, int r) {
    return static_cast<EdgeKey>(r) * grid.columns + static_cast<EdgeKey>(c);
  };
  switch (edge) {
    case kBottom:
      return 2 * node(column, row);
    case kTop:
      return 2 * node(column, row + 1);
    case kLeft:
      return 2 * node(column, row) + 1;
    case kRight:
      return 2 * node(column + 1, row) + 1;
  }
  return -1;
}

// Interpolated from the edge's lower node to its upper one, whichever cell asks, so a point
// shared by two cells is the same to the bit.
ContourPoint crossing(const GridSamples& grid, EdgeKey key, double level) {
  const EdgeKey node = key / 2;
  const bool vertical = key % 2 == 1;
  const int column = static_cast<int>(node % grid.columns);
  const int row = static_cast<int>(node / grid.columns);
  const double from = grid.at(column, row);
  const double to = vertical ? grid.at(column, row + 1) : grid.at(column + 1, row);
  const double t = (level - from) / (to - from);
  if (vertical) {
    return {grid_x(grid, column), grid_y(grid, row + t)};
  }
  return {grid_x(grid, column + t), grid_y(grid, row)};
}

using EdgePair = std::array<Edge, 2>;

// The edge pairs of one cell for the corner pattern `above` (bit 0 bottom-left, 1 bottom-right,
// 2 top-right, 3 top-left). A pattern and its complement cross the same edges.
int cell_edges(int above, bool centre_above, std::array<EdgePair, 2>* pairs) {
  switch (above) {
    case 1:
    case 14:
      (*pairs)[0] = {kLeft, kBottom};
      return 1;
    case 2:
    case 13:
      (*pairs)[0] = {kBottom, kRight};
      return 1;
    case 3:
    case 12:
      (*pairs)[0] = {kLeft, kRight};
      return 1;
    case 4:
    case 11:
      (*pairs)[0] = {kRight, kTop};
      return 1;
    case 6:
    case 9:
      (*pairs)[0] = {kBottom, kTop};
      return 1;
    case 7:
    case 8:
      (*pairs)[0] = {kLeft, kTop};
      return 1;
    case 5:     // bottom-left and top-right above
    case 10: {  // bottom-right and top-left above
      // Cut off the bottom-left and top-right corners, or the bottom-right and top-left ones:
      // the pair the centre does not join.
      const bool cut_bottom_left = (above == 5) != centre_above;
      if (cut_bottom_left) {
        (*pairs)[0] = {kLeft, kBottom};
        (*pairs)[1] = {kRight, kTop};
      } else {
        (*pairs)[0] = {kBottom, kRight};
        (*pairs)[1] = {kLeft, kTop};
      }
      return 2;
    }
    default:  // 0 and 15: all corners on one side
      return 0;
  }
}

std::vector<KeyedSegment> keyed_segments(const GridSamples& grid, double level) {
  validate_grid(grid, "contour");
  std::vector<KeyedSegment> segments;
  for (int row = 0; row + 1 < grid.rows; ++row) {
    for (int column = 0; column + 1 < grid.columns; ++column) {
      const std::array<double, 4> corners = {grid.at(column, row), grid.at(column + 1, row),
                                             grid.at(column + 1, row + 1),
                                             grid.at(column, row + 1)};
      int above = 0;
      bool finite = true;
      for (int k = 0; k < 4; ++k) {
        finite = finite && std::isfinite(corners[k]);
        above |= (corners[k] >= level ? 1 : 0) << k;
      }
      if (!finite) {
        continue;
      }
      const double centre = (corners[0] + corners[1] + corners[2] + corners[3]) / 4.0;
      std::array<EdgePair, 2> pairs;
      const int count = cell_edges(above, centre >= level, &pairs);
      for (int k = 0; k < count; ++k) {
        segments.push_back(
            {edge_key(grid, column, row, pairs[k][0]), edge_key(grid, column, row, pairs[k][1])});
      }
    }
  }
  return segments;
}

}  // namespace

std::vector<ContourSegment> contour_segments(const GridSamples& grid, double level) {
  std::vector<ContourSegment> segments;
  for (const KeyedSegment& keyed : keyed_segments(grid, level)) {
    segments.push_back({crossing(grid, keyed.a, level), crossing(grid, keyed.b, level)});
  }
  return segments;
}

std::vector<ContourLine> contour_lines(const GridSamples& grid, double level) {
  const std::vector<KeyedSegment> segments = keyed_segments(grid, level);
  // Each edge is shared by at most two cells, so it ends at most two segments.
  std::unordered_map<EdgeKey, std::array<int, 2>> segments_at;
  for (int s = 0; s < static_cast<int>(segments.size()); ++s) {
    for (const EdgeKey key : {segments[s].a, segments[s].b}) {
      auto [entry, inserted] = segments_at.try_emplace(key, std::array<int, 2>{s, -1});
      if (!inserted) {
        entry->second[1] = s;
      }
    }
  }
  std::vector<bool> used(segments.size(), false);
  // The unused segment that continues the chain at `key`, or -1.
  const auto next_at = [&](EdgeKey key) {
    for (const int s : segments_at.at(key)) {
      if (s >= 0 && !used[s]) {
        return s;
      }
    }
    return -1;
  };
  const auto other_end = [&](int s, EdgeKey key) {
    return segments[s].a == key ? segments[s].b : segments[s].a;
  };

  std::vector<ContourLine> lines;
  for (int start = 0; start < static_cast<int>(segments.size()); ++start) {
    if (used[start]) {
      continue;
    }
    used[start] = true;
    std::deque<EdgeKey> chain = {segments[start].a, segments[start].b};
    for (int s = next_at(chain.back()); s >= 0; s = next_at(chain.back())) {
      used[s] = true;
      chain.push_back(other_end(s, chain.back()));
    }
    ContourLine line;
    line.closed = chain.size() > 2 && chain.front() == chain.back();
    if (!line.closed) {
      for (int s = next_at(chain.front()); s >= 0; s = next_at(chain.front())) {
        used[s] = true;
        chain.push_front(other_end(s, chain.front()));
      }
    }
    for (const EdgeKey key : chain) {
      line.points.push_back(crossing(grid, key, level));
    }
    lines.push_back(std::move(line));
  }
  return lines;
}

}  // namespace eglider::plot
