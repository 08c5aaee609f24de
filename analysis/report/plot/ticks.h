#pragma once
// Where an axis puts its ticks. Linear axes step by 1, 2 or 5 times a power of ten, Heckbert's
// "nice numbers" (Graphics Gems, 1990), choosing among them as Wilkinson-style labelling does
// (Talbot, Lin and Hanrahan 2010) but scored on one criterion only: the tick count nearest the
// target. Log axes tick at whole decades.
#include <vector>

namespace eglider::plot {

// A range widened outwards to whole multiples of a nice step (Heckbert's loose labelling), the
// step whose widened range holds the tick count nearest the target (the smaller on a tie).
struct NiceRange {
  double lo = 0.0;
  double hi = 1.0;
  double step = 0.2;
};

// Requires lo < hi and target >= 2. [0, 1] with 6 gives [0, 1] by 0.2; [-42, 112] with 5 gives
// [-50, 150] by 50; [0, 1045] with 6 gives [0, 1200] by 200.
NiceRange nice_range(double lo, double hi, int target);

// The multiples k * step inside [lo, hi] (within a billionth of the step, so the ends of an
// already nice range are kept) for the 1-2-5 step whose tick count comes nearest `target`
// (the smaller step on a tie). Each
// is written as the integer k * m scaled once by 10^e, so 0.6 comes out as 0.6 and not
// 0.6000000000000001.
std::vector<double> linear_ticks(double lo, double hi, int target);

// Whole decades inside [lo, hi] (0 < lo < hi), every second, third, ... decade when more than
// `most` would be needed. When fewer than two decades fall inside, linear ticks instead.
std::vector<double> log_ticks(double lo, double hi, int most);

// 2, 3, ..., 9 times each decade inside [lo, hi], for unlabelled minor ticks; none when the
// range spans more than six decades (they would crowd into a grey smear).
std::vector<double> log_minor_ticks(double lo, double hi);

// [lo, hi] widened outwards to whole decades (0 < lo <= hi).
void widen_to_decades(double* lo, double* hi);

}  // namespace eglider::plot
