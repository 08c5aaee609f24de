// Stand-in when Boost.Odeint is not installed (libboost-dev): the peer reports itself skipped.
#include <stdexcept>

#include "bench/peers/odeint_thrust.h"

namespace eglider::bench {

bool odeint_peer_built() {
  return false;
}

OdeintRunStats run_odeint_rk4(const DynamicsModel&, const UniformField*, const GridField*,
                              const TranslationalState*, long long, double, long long, int, int,
                              bool) {
  throw std::runtime_error("the Boost.Odeint + Thrust peer was not built (no Boost headers)");
}

}  // namespace eglider::bench
