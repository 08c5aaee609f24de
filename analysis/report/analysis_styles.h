#pragma once
// How the analysis figures draw an equilibrium's stability class, the same in every map and
// table: a distinct marker shape and colour per class, so the classes read in greyscale too;
// and the helpers every analysis figure shares.
#include <string>
#include <vector>

#include "analysis/report/plot/figure.h"
#include "analysis/report/plot/grid_samples.h"
#include "host/outputs/output_reader.h"

namespace eglider {

// The grid the plots draw, from a map as the readers give it (host/outputs/output_reader.h).
plot::GridSamples grid_samples(const SampledImage& image);

// "stable", "gyroscopically stable", "unstable"; "unknown" outside 0..2.
std::string class_display_name(int equilibrium_class);

// One MarkerMark per class with the points of that class, labelled "stable (n)" and so on, all
// three always present so the legend reads the same on every map. classes[i] belongs to (x[i],
// y[i]); classes outside 0..2 are left out.
std::vector<plot::MarkerMark> equilibrium_markers(const std::vector<double>& x,
                                                  const std::vector<double>& y,
                                                  const std::vector<int>& classes);

// Sets the figure's height so that its plot area has the data's aspect dy/dx at the figure's
// width (equal-aspect maps then fill their frame instead of being padded), within
// [min_px, max_px].
void fit_height_to_aspect(plot::Figure* figure, double dx, double dy, double min_px = 280.0,
                          double max_px = 900.0);

// Adds a LineMark's points with a NaN between consecutive points on opposite sides of the body
// (x changes sign), so a curve along the sub-solar line never runs through the asteroid.
void break_across_body(std::vector<double>* x, std::vector<double>* y);

}  // namespace eglider
