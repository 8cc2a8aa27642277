// Integration of a domain's continuous-time dynamics over one control step dt (thesis §5.6-5.9).
//   euler    — the thesis' scheme: fixed Euler sub-steps of `substep` (0.001 s), the saturation
//              applied after every sub-step (the default);
//   rk4      — classical Runge-Kutta with the same sub-step, through Boost.Odeint;
//   adaptive — Dormand-Prince 5(4) with error control (abs/rel 1e-9), through Boost.Odeint.
// For rk4 and adaptive the saturation is applied once, at the end of the control step.
//   requires: dt > 0, substep in (0, dt]; f writes dxdt of x's size.
//   ensures:  x advanced by dt (euler, rk4: ⌈dt/substep⌉ sub-steps; adaptive: to the tolerance);
//             a non-finite x is left for the domain's step to report (a NumericalError).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace apibrm {

enum class Integrator { euler, rk4, adaptive };
Integrator parse_integrator(const std::string& name);  // "euler" | "rk4" | "adaptive"
std::string to_string(Integrator i);

using OdeState = std::vector<double>;
// dx/dt = f(x) (the control is held constant over the step).
using OdeRhs = std::function<void(const OdeState& x, OdeState& dxdt)>;
// Projection applied after a (sub-)step, e.g. velocity saturation; may be empty.
using OdeClamp = std::function<void(OdeState& x)>;

void integrate(const OdeRhs& f, OdeState& x, double dt, double substep, Integrator method, const OdeClamp& clamp);

}  // namespace apibrm
