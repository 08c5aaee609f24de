#pragma once
// FP64 operations per trajectory step, counted by hand from the source the kernels inline
// (kernels/integrate/rk4.h, kernels/propagate.h, kernels/physics/*.h, kernels/fields/trilinear.h),
// with an FMA counted as 2 flops (the convention of the FP64 peak, 64 FMA lanes x 2 per SM per
// clock) and each FP64 sqrt or division counted as the ~8 DFMA/DMUL of its SASS sequence after the
// MUFU seed. These are estimates; run-all.sh replaces them with Nsight Compute's counts
// (sm__sass_thread_inst_executed_op_{dadd,dmul,dfma}_pred_on.sum, flops = dadd + dmul + 2 dfma)
// wherever ncu can read the counters, and summary.md says which one each number used.
//
// RHS of W1 (TranslationalRhs<UniformField>: CW frame, point mass, cannonball SRP, no shadow):
//   gravity  r.r (1 DMUL + 2 DFMA = 5), sqrt (8), r2 * sqrt (1), 1 / x (8), -mu * (1),
//            times r (3)                                                             27
//   SRP      AU / a (8, loop-invariant under CW), |a| AU^2/a^2 (2), times the Sun
//            direction (3)                                                          13
//   Q/M E    3 DMUL (loop-invariant)                                                  3
//   sums     gravity + SRP + electric (6), + frame (3)                                9
//   frame    2n v_y + 3n^2 x (1 DMUL + 1 DFMA = 3), -2n v_x (1), -n^2 z (1)           5
//   total ~57, of which ~14 are loop-invariant that nvcc may hoist: ~45 executed per RHS.
// RK4 step (propagate_rk4 + rk4_step), per step:
//   4 RHS (k2, k3, k4, and k1 of the next step)                                    180
//   3 stage combinations y + h c k: 6 x (DFMA with 0 + DFMA) = 6 x 4 x 3            72
//   final combination: 6 x (4 DFMA + 1 DFMA) = 6 x 10                               60
//   t1 = min(T, (i+1) h), h = t1 - t, t + h/2                                       4
//   impact and escape events: |r1| (5 + 8), two subtractions                        15
//   total                                                                       ~330
namespace eglider::bench {

constexpr double kFlopsRk4Uniform = 330.0;

// W2 adds, per RHS, the gridded sampler in place of the uniform field's 3 DMUL:
//   node coordinates: r + centre - origin (6 DADD), / spacing (3 divisions, 24)       30
//   cell fractions: c - floor(c) (3), 1 - f (3)                                        6
//   W2(b)/(c) trilinear: 8 corners x (2 DMUL weights + 4 DFMA accumulate = 10)        80
//   mirror signs (2 DMUL), field scale (3 DMUL), Q/M E (3 DMUL)                        8
//   so ~124 per RHS, ~496 per step: W2(b) precise and W2(c) global-fp64 ~330 + 496 - 12.
// W2(a) hw-linear: the same cell location (36), texel coordinates i + f + 0.5 (6), signs,
//   scale and Q/M (8): ~50 per RHS, ~200 per step. The 32 (b, c) or 4 (a) fetches per step and
//   the F2F.F64.F32 conversions of texture values are not FP64 flops.
constexpr double kFlopsRk4Trilinear = 815.0;
constexpr double kFlopsRk4HardwareLinear = 520.0;

// W3: one dopri5 trial (accepted or rejected) with the W2(b) sampler:
//   6 RHS (k2..k7; k1 is FSAL) x (45 + 124)                                       1014
//   stage combinations: 20 coefficient terms x 6 x 2, + 6 x 6 x 2 for y + h sum      312
//   error estimate: 6 x (6 terms x 2 + scale 4 + division 8 + square 2)              156
//   dense-output coefficients: 6 x 6 terms x 2                                        72
//   norm sqrt, step factor pow (~40), events (15)                                     65
//   total                                                                       ~1620
constexpr double kFlopsDopri5TrialTrilinear = 1620.0;

}  // namespace eglider::bench
