#pragma once
// Host interface of the device-side dispersion draws; includes no CUDA headers so g++ translation
// units (the GPU tests) can use it.
#include <vector>

#include "kernels/dispersion/dispersion_plan.h"

namespace eglider {

// draw_sample for samples [first, first + count), one thread per sample, computed on the device.
std::vector<SampleDraws> draw_samples_gpu(const DispersionPlan& plan, long long first,
                                          long long count);

}  // namespace eglider
