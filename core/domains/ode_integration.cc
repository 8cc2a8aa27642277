#include "core/domains/ode_integration.h"

#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "core/error.h"

namespace apibrm {

Integrator parse_integrator(const std::string& name) {
  if (name == "euler") return Integrator::euler;
  if (name == "rk4") return Integrator::rk4;
  if (name == "adaptive") return Integrator::adaptive;
  throw ConfigError("domain.integrator = \"" + name + "\": must be \"euler\", \"rk4\" or \"adaptive\"");
}

std::string to_string(Integrator i) {
  switch (i) {
    case Integrator::euler: return "euler";
    case Integrator::rk4: return "rk4";
    case Integrator::adaptive: return "adaptive";
  }
  return "?";
}

void integrate(const OdeRhs& f, OdeState& x, double dt, double substep, Integrator method, const OdeClamp& clamp) {
  namespace odeint = boost::numeric::odeint;
  auto system = [&](const OdeState& s, OdeState& d, double /*t*/) { f(s, d); };
  if (method == Integrator::euler) {
    const long n = std::max(1L, std::lround(dt / substep));
    const double h = dt / static_cast<double>(n);
    OdeState d(x.size());
    for (long k = 0; k < n; ++k) {
      f(x, d);
      for (size_t i = 0; i < x.size(); ++i) x[i] += h * d[i];
      if (clamp) clamp(x);
    }
    return;
  }
  if (method == Integrator::rk4) {
    odeint::integrate_const(odeint::runge_kutta4<OdeState>(), system, x, 0.0, dt, substep);
  } else {
    odeint::integrate_adaptive(odeint::make_controlled(1e-9, 1e-9, odeint::runge_kutta_dopri5<OdeState>()), system, x,
                               0.0, dt, substep);
  }
  if (clamp) clamp(x);
}

}  // namespace apibrm
