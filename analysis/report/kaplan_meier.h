#pragma once
// The Kaplan-Meier estimate of a survival function from right-censored times, with Greenwood's
// variance and a pointwise confidence band on the log(-log S) scale (Kalbfleisch and Prentice
// 1980), which stays inside [0, 1] and is accurate in the tails where the plain band is not.
#include <optional>
#include <vector>

namespace eglider {

// The curve at one distinct event time t_j: S(t) = survival on [t_j, t_{j+1}).
struct KaplanMeierStep {
  double time = 0.0;
  long long at_risk = 0;            // n_j: subjects whose time is >= t_j (censored at t_j included)
  long long events = 0;             // d_j: events at exactly t_j
  double survival = 1.0;            // prod over t_i <= t_j of (1 - d_i / n_i)
  double greenwood_variance = 0.0;  // S^2 sum d_i / (n_i (n_i - d_i)); infinite once S = 0
  double lower = 1.0;               // the band at the confidence of `z`
  double upper = 1.0;
};

struct KaplanMeierCurve {
  long long subjects = 0;    // subjects with a finite time: the ones the curve is estimated from
  long long non_finite = 0;  // subjects whose time is NaN or infinite: left out, and counted
  long long events = 0;
  std::vector<KaplanMeierStep> steps;  // one per distinct event time, ascending; S = 1 before
  // inf { t : S(t) <= 0.5 }, and its interval from the band (Brookmeyer and Crowley 1982):
  // [inf { t : lower(t) <= 0.5 }, inf { t : upper(t) <= 0.5 }]. Empty: not reached.
  std::optional<double> median;
  std::optional<double> median_lower;
  std::optional<double> median_upper;
};

// `event[i]` true: subject i had the event at time[i]; false: it was censored at time[i]. At a
// tie, events come before censorings (a subject censored at t_j was at risk at t_j). z is the
// normal quantile of the band (1.96 for 95%). Where S = 0 the band collapses to [0, 0]. A time
// that is NaN or infinite has no place on the time axis: that subject is left out and counted
// in `non_finite`, so the caller can say so.
KaplanMeierCurve kaplan_meier(const std::vector<double>& time, const std::vector<bool>& event,
                              double z = 1.959963984540054);

// The step in force at time t (right-continuous: the step at t_j counts at t_j); before the
// first event, S = 1 with every subject at risk and `time` = t.
KaplanMeierStep survival_at(const KaplanMeierCurve& curve, double t);

}  // namespace eglider
