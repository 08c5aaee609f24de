#pragma once
// Legendre coefficients a_l of a surface potential phi_s(mu) = sum a_l P_l(mu), mu = cos of the
// angle from the sub-solar point (physics_refs.md section 2).
#include <vector>

namespace eglider {

// a_0 = (day + night)/2, a_1 = (day - night)/2: exact at both poles.
std::vector<double> two_term_coefficients(double day_V, double night_V);

// day for mu > 0, night for mu < 0, truncated at l_max. The series converges slowly (Gibbs), so
// it does not hit day/night at the poles.
std::vector<double> step_coefficients(double day_V, double night_V, int l_max);

// phi_s = (day + night)/2 + (day - night)/2 tanh(mu/w)/tanh(1/w), projected by Gauss-Legendre
// quadrature, then a_0 and a_1 corrected so that the truncated series equals day at mu = 1 and
// night at mu = -1 exactly. Needs l_max >= 1.
std::vector<double> tanh_coefficients(double day_V, double night_V, double width_mu, int l_max);

double tanh_profile(double mu, double day_V, double night_V, double width_mu);

}  // namespace eglider
