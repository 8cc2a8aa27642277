// The truth on the circle testbed (core/domains/circle/circle.h), exactly, from its Fourier
// representation. A function on R/Z × A is f(x, a) = Σ_{j∈Z} c_a(j) e^{2πijx} with c_a(−j) the
// conjugate of c_a(j) (CircleFunction keeps j = 0..L). The circle's transition acts on e^{2πijx} by
// one multiplier per action,
//   (P_a e_j)(x) = E e^{2πij(x + d_a + ξ)} = m_{a,j} e_j(x),   m_{a,j} = e^{2πij d_a} e^{−2π²σ²j²},
// so for a state-independent policy π (probabilities p_a) the Bellman operator acts frequency by
// frequency on the |A|-vector c(j) = (c_a(j))_a:
//   (T^π f)(j) = r̂(j) + γ M_j 1 pᵀ f(j),   M_j = diag(m_{a,j}),   r̂_a(j) = (u_{a,j} − i v_{a,j}) c j^{−q} / 2,
// and Q^π(j) = (I − γ M_j 1 pᵀ)⁻¹ r̂(j) = r̂(j) + γ M_j 1 s_j,  s_j = pᵀr̂(j) / (1 − γ pᵀM_j 1)
// (Sherman–Morrison: one |A| × |A| block per frequency; Q^π(0) = 0, the reward has no mean).
// Norms under ν = uniform × ν_A by Parseval: ‖f‖²_{2,ν} = Σ_a ν_a (|c_a(0)|² + 2 Σ_{j≥1} |c_a(j)|²);
// in the periodic kernel's RKHS (per action independent, eigenvalues |j|^{−b}):
//   ‖f‖²_H = Σ_a (|c_a(0)|² + 2 Σ_{j≥1} j^b |c_a(j)|²).
// β of the behaviour chain Z_t = (x_t, a_t) (Davydov: β(k) = ∫ ‖P^k(z, ·) − ν‖_TV ν(dz)): x_{t+k} − x_t
// given a_t has the Fourier coefficients m_{a_t,j} μ_j^{k−1} (μ_j = Σ_a p_a m_{a,j}) and a_{t+k} is a
// fresh draw, so β(k) = Σ_a p_a ½ ∫ |f_{a,k}(y) − 1| dy, by the trapezoid rule on `quadrature` points.
//   requires: policy and behaviour probabilities over the domain's actions (≥ 0, sum 1); lag ≥ 1;
//             quadrature ≥ 64; L ≥ 0.
//   ensures:  q_pi() is T^π's fixed point up to rounding (bellman_image(q_pi()) = q_pi()); β(k) in
//             [0, 1], non-increasing in k; norms ≥ 0.
#pragma once

#include <complex>
#include <Eigen/Core>
#include <vector>

#include "core/domains/circle/circle.h"
#include "core/rl/q_function.h"
#include "core/types.h"

namespace apibrm::theory {

using Complex = std::complex<double>;

struct CircleFunction {
  std::vector<std::vector<Complex>> c;  // c[a][j], j = 0..L (the same L for every action)
  // Per action, Σ_{j>L} 2|c_a(j)|², or a bound of it (empty: no frequency beyond L).
  std::vector<double> tail2;

  double tail(const Vector& nu) const;  // Σ_a ν_a tail2[a]

  long frequencies() const { return c.empty() ? 0 : static_cast<long>(c.front().size()) - 1; }  // L
  double value(double x, Action a) const;
};

// m_{a,j} = e^{2πij d_a} e^{−2π²σ²j²}, the transition's multiplier of e^{2πijx} under action a.
Complex circle_multiplier(const Circle& domain, Action a, long j);

class CircleTruth {
 public:
  // policy: p_a of the evaluated state-independent π; behaviour: the data's action law (ν_A).
  CircleTruth(const Circle& domain, Vector policy, Vector behaviour);

  Complex multiplier(Action a, long j) const { return circle_multiplier(domain_, a, j); }
  CircleFunction reward() const;               // r̂, L = J
  CircleFunction q_pi() const;                 // L = J
  CircleFunction bellman_image(const CircleFunction& f) const;  // T^π f, L = max(L_f, J)
  double beta(long lag, int quadrature = 4096) const;
  // β of the position x_t alone, itself a Markov chain under ν_A: its lag-k transition has the Fourier
  // coefficients μ_j^k, so β_x(k) = ½ ∫ |f_k(y) − 1| dy (≤ β(k): x_t is a function of Z_t).
  double position_beta(long lag, int quadrature = 4096) const;
  const Vector& policy() const { return p_; }
  const Vector& behaviour() const { return nu_; }

 private:
  long beta_frequencies(long lag, int quadrature) const;
  std::vector<Complex> mean_multipliers(long L) const;  // μ_j = Σ_a ν_a m_{a,j}, j = 0..L

  const Circle& domain_;
  Vector p_, nu_;
};

// The concentrability coefficient c(m) = ‖d(ρ(P^π)^m)/dν‖_{2,ν} (Definition 4.2, eq. 4.14, with
// m1 = 0: the quantity `check concentrability` estimates) of the circle, for the state-independent
// policy π (a₀ ~ π) from ρ = the domain's initial law (von Mises(init_mean, κ) or uniform) and ν the
// law of the offline data: episodes of `steps` uniform actions from ρ, ν = (1/T) Σ_{t<T} g_t × uniform
// actions. The state densities by their Fourier coefficients (ρ̂(j) = e^{−2πij·mean} I_j(κ)/I_0(κ),
// times Σ_a p_a conj(m_{a,j}) per step), then
//   c(m)² = |A| Σ_a π(a)² ∫ f_m(x)² / g(x) dx        (the trapezoid rule on `quadrature` points).
//   requires: m ≥ 0, steps ≥ 1, κ ≤ 500 (std::cyl_bessel_i), quadrature ≥ 256.
//   ensures:  c(m) ≥ √(|A| Σ_a π(a)²) ≥ 1; with κ = 0 exactly that for every m.
double circle_concentrability(const Circle& domain, const Vector& policy, long m, int steps, int quadrature = 4096);

// The laws of check bound and check rate at the N grid points i/N, as weights summing to 1: ρ, the
// initial law (the von Mises density e^{κ(cos 2π(x − mean) − 1)}, or uniform), and ν's state law, that
// of the offline data (1/T) Σ_{t<T} ρ P_u^t (episodes of T = steps uniform actions from ρ; the ν of
// circle_concentrability, by the same Fourier coefficients).
//   requires: N ≥ 64, steps ≥ 1, κ ≤ 500.
Vector circle_initial_weights(const Circle& domain, int N);
Vector circle_data_weights(const Circle& domain, int steps, int N);

// f at the N grid points i/N, every action (N × |A|), by one inverse FFT per action.
//   requires: N a power of two > 2 L.
Matrix on_grid(const CircleFunction& f, int N);

// ‖f − g‖²_{2,ν}, ν = uniform × nu (the frequencies either has; tail bounds added).
double distance2(const CircleFunction& f, const CircleFunction& g, const Vector& nu);
// ‖f‖²_H of the periodic kernel k_b (per action), over the frequencies f has.
double rkhs_norm2(const CircleFunction& f, double b);

// Q̂ = Σ_u α_u κ(·, z_u) + b on the periodic kernel in Fourier form, frequencies 0..L (at most the
// kernel's terms when it is truncated: then exact); c_a(0) = b + Σ_{u∈a} α_u and
// c_a(j) = j^{−b} Σ_{u∈a} α_u e^{−2πij x_u} (times e^{−2π² v j²} for a law point u of the map,
// the embedding of the wrapped Gaussian N(x_u, v): periodic_kernel.h). In closed form (b even)
// the frequencies beyond L are summed exactly for the observed points through the kernel k_{2b}
// (coefficients j^{−2b}: Σ_{j≥1} 2 j^{−2b} |S_j|² = Σ_{u,v} α_u α_v (k_{2b}(x_u − x_v) − 1), minus the
// frequencies up to L), plus a bound for the law points' (2 (Σ|α_u|)² Σ_{j>L} j^{−2b} e^{−4π²vj²}),
// by the triangle inequality: tail2 is then exact up to rounding (~1e-14) and that bound.
// O(points · L + points²/A), on every core, the same bits on any number of threads.
//   requires: q on a StateActionPeriodic with one state component; its points' action parts ψ(a).
CircleFunction fourier_of(const KernelQFunction& q, const StateActionMap& map, long L);

}  // namespace apibrm::theory
