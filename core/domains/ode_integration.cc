#include "core/names.h"
#include "core/domains/ode_integration.h"

#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "core/error.h"

namespace apibrm {

namespace {
constexpr NameTable<Integrator, 3> kIntegrators{{{Integrator::euler, "euler"}, {Integrator::rk4, "rk4"}, {Integrator::adaptive, "adaptive"}}};
}  // namespace

Integrator parse_integrator(const std::string& name) { return parse_name(kIntegrators, name, "domain.integrator"); }

std::string to_string(Integrator i) { return name_of(kIntegrators, i); }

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
