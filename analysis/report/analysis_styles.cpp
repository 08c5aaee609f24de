#include "analysis/report/analysis_styles.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/report/plot/plot_frame.h"

namespace eglider {
namespace {

struct ClassStyle {
  const char* name;
  plot::MarkerShape shape;
  plot::Color color;
};

// White discs for the stable points: light on a dark map and on white paper alike (outlined),
// orange diamonds for the linearly held ones, vermillion triangles for the unstable.
const ClassStyle kStyles[kEquilibriumClassCount] = {
    {"stable", plot::MarkerShape::kCircle, plot::kWhite},
    {"gyroscopically stable", plot::MarkerShape::kDiamond, plot::okabe_ito(1)},
    {"unstable", plot::MarkerShape::kTriangleUp, plot::okabe_ito(3)},
};

}  // namespace

plot::GridSamples grid_samples(const SampledImage& image) {
  plot::GridSamples grid;
  grid.x_first = image.x_first;
  grid.x_last = image.x_last;
  grid.y_first = image.y_first;
  grid.y_last = image.y_last;
  grid.columns = image.columns;
  grid.rows = image.rows;
  grid.values = image.values;
  return grid;
}

std::string class_display_name(int equilibrium_class) {
  return equilibrium_class >= 0 && equilibrium_class < kEquilibriumClassCount
             ? kStyles[equilibrium_class].name
             : "unknown";
}

std::vector<plot::MarkerMark> equilibrium_markers(const std::vector<double>& x,
                                                  const std::vector<double>& y,
                                                  const std::vector<int>& classes) {
  std::vector<plot::MarkerMark> marks;
  for (int c = 0; c < kEquilibriumClassCount; ++c) {
    plot::MarkerMark mark;
    mark.shape = kStyles[c].shape;
    mark.color = kStyles[c].color;
    mark.size_px = 9.0;
    for (std::size_t i = 0; i < classes.size(); ++i) {
      if (classes[i] == c) {
        mark.x.push_back(x[i]);
        mark.y.push_back(y[i]);
      }
    }
    mark.label = std::string(kStyles[c].name) + " (" + std::to_string(mark.x.size()) + ")";
    marks.push_back(std::move(mark));
  }
  return marks;
}

void fit_height_to_aspect(plot::Figure* figure, double dx, double dy, double min_px,
                          double max_px) {
  const plot::PlotFrame frame = plot::plot_frame(*figure);
  const double margins_px = figure->height_px - frame.height;
  figure->height_px = std::clamp(margins_px + frame.width * dy / dx, min_px, max_px);
}

void break_across_body(std::vector<double>* x, std::vector<double>* y) {
  std::vector<double> bx, by;
  for (std::size_t i = 0; i < x->size(); ++i) {
    if (i > 0 && ((*x)[i - 1] < 0.0) != ((*x)[i] < 0.0)) {
      bx.push_back(std::numeric_limits<double>::quiet_NaN());
      by.push_back(std::numeric_limits<double>::quiet_NaN());
    }
    bx.push_back((*x)[i]);
    by.push_back((*y)[i]);
  }
  *x = std::move(bx);
  *y = std::move(by);
}

}  // namespace eglider
