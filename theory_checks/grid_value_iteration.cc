#include "theory_checks/grid_value_iteration.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace apibrm::theory {

namespace {

void validate(const GridSpec& g, int dim) {
  if (g.lo.size() != dim || g.hi.size() != dim || static_cast<int>(g.nodes.size()) != dim)
    throw InputError("grid: the box and the node counts need one entry per state variable (" + std::to_string(dim) + ")");
  double total = 1;
  for (int i = 0; i < dim; ++i) {
    if (!(g.hi(i) > g.lo(i)) || !std::isfinite(g.lo(i)) || !std::isfinite(g.hi(i)))
      throw InputError("grid: variable " + std::to_string(i) + " needs lo < hi, both finite");
    if (g.nodes[static_cast<size_t>(i)] < 2) throw InputError("grid: at least 2 nodes per variable");
    total *= g.nodes[static_cast<size_t>(i)];
  }
  if (total > 5e6) throw InputError("grid: more than 5e6 nodes");
}

}  // namespace

GridQFunction::GridQFunction(GridSpec grid, Matrix node_q) : g_(std::move(grid)), q_(std::move(node_q)) {}

void GridQFunction::corners(const State& s, std::vector<Index>& index, std::vector<double>& weight) const {
  const int d = static_cast<int>(g_.nodes.size());
  std::vector<Index> base(static_cast<size_t>(d));
  std::vector<double> frac(static_cast<size_t>(d));
  for (int i = 0; i < d; ++i) {
    const int n = g_.nodes[static_cast<size_t>(i)];
    const double x = std::clamp(s(i), g_.lo(i), g_.hi(i));
    const double u = (x - g_.lo(i)) / (g_.hi(i) - g_.lo(i)) * (n - 1);
    const Index j = std::min<Index>(n - 2, static_cast<Index>(std::floor(u)));
    base[static_cast<size_t>(i)] = j;
    frac[static_cast<size_t>(i)] = u - static_cast<double>(j);
  }
  index.assign(size_t{1} << d, 0);
  weight.assign(size_t{1} << d, 1.0);
  for (size_t c = 0; c < index.size(); ++c) {
    Index flat = 0;
    for (int i = 0; i < d; ++i) {
      const bool up = (c >> i) & 1U;
      flat = flat * g_.nodes[static_cast<size_t>(i)] + base[static_cast<size_t>(i)] + (up ? 1 : 0);
      weight[c] *= up ? frac[static_cast<size_t>(i)] : 1.0 - frac[static_cast<size_t>(i)];
    }
    index[c] = flat;
  }
}

Vector GridQFunction::values(const State& s) const {
  std::vector<Index> idx;
  std::vector<double> w;
  corners(s, idx, w);
  Vector q = Vector::Zero(q_.cols());
  for (size_t c = 0; c < idx.size(); ++c)
    if (w[c] != 0.0) q += w[c] * q_.row(idx[c]).transpose();
  return q;
}

GridValueIterationResult grid_value_iteration(const Domain& domain, const GridSpec& grid, int draws, Rng& rng, double tolerance,
                                              int max_iterations) {
  const int d = domain.state_dim(), na = domain.num_actions();
  validate(grid, d);
  require(draws >= 1, "draws", draws, ">= 1");
  Index nodes = 1;
  for (int n : grid.nodes) nodes *= n;
  const GridQFunction shape(grid, Matrix::Zero(nodes, na));
  // The node states, row-major (the last variable fastest).
  auto node_state = [&](Index flat) {
    State s(d);
    for (int i = d - 1; i >= 0; --i) {
      const int n = grid.nodes[static_cast<size_t>(i)];
      s(i) = grid.lo(i) + (grid.hi(i) - grid.lo(i)) * static_cast<double>(flat % n) / (n - 1);
      flat /= n;
    }
    return s;
  };
  // The sampled model, drawn once: per (node, action) the mean reward and the averaged
  // interpolation weights of the non-terminal next states (a sparse row).
  const double gamma = domain.discount();
  std::vector<double> reward(static_cast<size_t>(nodes * na));
  std::vector<Index> offsets(1, 0), cols;
  std::vector<double> vals;
  std::vector<Index> idx;
  std::vector<double> w;
  for (Index x = 0; x < nodes; ++x) {
    const State s = node_state(x);
    for (int a = 0; a < na; ++a) {
      double r = 0;
      std::vector<std::pair<Index, double>> row;
      for (int k = 0; k < draws; ++k) {
        const StepResult step = domain.step(s, a, rng);
        r += step.reward / draws;
        if (step.terminal) continue;
        shape.corners(step.next_state, idx, w);
        for (size_t c = 0; c < idx.size(); ++c)
          if (w[c] != 0.0) row.emplace_back(idx[c], w[c] / draws);
      }
      std::sort(row.begin(), row.end());
      for (size_t i = 0; i < row.size(); ++i) {
        if (i > 0 && row[i].first == row[i - 1].first) {
          vals.back() += row[i].second;
        } else {
          cols.push_back(row[i].first);
          vals.push_back(row[i].second);
        }
      }
      reward[static_cast<size_t>(x * na + a)] = r;
      offsets.push_back(static_cast<Index>(cols.size()));
    }
  }
  Matrix q = Matrix::Zero(nodes, na);
  Vector v = Vector::Zero(nodes);
  GridValueIterationResult out;
  for (out.iterations = 1; out.iterations <= max_iterations; ++out.iterations) {
    double change = 0;
    for (Index x = 0; x < nodes; ++x)
      for (int a = 0; a < na; ++a) {
        const size_t row = static_cast<size_t>(x * na + a);
        double cont = 0;
        for (Index p = offsets[row]; p < offsets[row + 1]; ++p) cont += vals[static_cast<size_t>(p)] * v(cols[static_cast<size_t>(p)]);
        const double nq = reward[row] + gamma * cont;
        change = std::max(change, std::abs(nq - q(x, a)));
        q(x, a) = nq;
      }
    v = q.rowwise().maxCoeff();
    out.last_change = change;
    if (change <= tolerance) break;
  }
  out.iterations = std::min(out.iterations, max_iterations);
  out.q = std::make_shared<GridQFunction>(grid, std::move(q));
  return out;
}

}  // namespace apibrm::theory
