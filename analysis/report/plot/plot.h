#pragma once
// eglider's SVG plotting module, everything a report writer needs: build a Figure (figure.h)
// from marks (marks.h), render it with render_svg, and, for large data, thin or bin scatter
// points first (scatter_decimation.h). docs/plotting.md describes the choices.
#include "analysis/report/plot/color.h"
#include "analysis/report/plot/figure.h"
#include "analysis/report/plot/marks.h"
#include "analysis/report/plot/number_format.h"
#include "analysis/report/plot/render_figure.h"
#include "analysis/report/plot/scatter_decimation.h"
