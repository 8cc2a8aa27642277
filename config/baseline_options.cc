#include "config/baseline_options.h"

#include <cmath>
#include <numbers>

#include "config/learner_options.h"
#include "config/option_fields.h"
#include "core/names.h"
#include "core/error.h"
#include "core/limits.h"

namespace apibrm {

namespace {

struct GridDefault {
  std::vector<int> variables;
  std::vector<double> low, high, counts, widths;  // widths empty: the spacing
};

// The per-domain defaults of the header.
GridDefault grid_default(const std::string& domain) {
  constexpr double pi = std::numbers::pi;
  if (domain == "inverted_pendulum") return {{0, 1}, {-pi / 4, -1}, {pi / 4, 1}, {3, 3}, {1, 1}};
  if (domain == "car_on_hill") return {{0, 1}, {-1, -3}, {1, 3}, {13, 13}, {}};
  if (domain == "cart_pole") return {{0, 1, 2, 3}, {-pi / 15, -2, -2.4, -2}, {pi / 15, 2, 2.4, 2}, {3, 3, 3, 3}, {}};
  if (domain == "bicycle_balance") return {{0, 1, 2, 3}, {-pi / 15, -2, -pi / 2, -2}, {pi / 15, 2, pi / 2, 2}, {3, 3, 3, 3}, {}};
  if (domain == "bicycle_ride")
    return {{0, 1, 2, 3, 4}, {-pi / 15, -2, -pi / 2, -2, -pi}, {pi / 15, 2, pi / 2, 2, pi}, {3, 3, 3, 3, 3}, {}};
  throw ConfigError("lspi.basis = \"rbf_grid\" on domain \"" + domain + "\": no default grid; set lspi.variables, lspi.rbf_low, lspi.rbf_high and lspi.rbf_counts");
}

std::vector<int> indices(const std::vector<double>& v, const std::string& key, int state_dim) {
  std::vector<int> out;
  for (double x : v) {
    require(x == std::floor(x) && x >= 0 && x < state_dim, key, x, "a state variable index in [0, " + std::to_string(state_dim) + ")");
    out.push_back(static_cast<int>(x));
  }
  return out;
}

Vector vec(const std::vector<double>& v) { return Eigen::Map<const Vector>(v.data(), static_cast<Index>(v.size())); }

// The grid of lspi.variables / lspi.rbf_* where given, else the domain's default; widths default
// to the spacing. rbf_grid, grid and bilinear are built on it.
struct GridSpec {
  std::vector<int> variables;
  Vector low, high, widths;
  std::vector<int> counts;
};

GridSpec grid_spec(const Config& c, const Domain& domain) {
  const bool given = !c.list("lspi.rbf_low").empty() || !c.list("lspi.rbf_high").empty() || !c.list("lspi.rbf_counts").empty();
  GridDefault g;
  if (given) {
    g = {indices(c.list("lspi.variables"), "lspi.variables", domain.state_dim()), c.list("lspi.rbf_low"), c.list("lspi.rbf_high"),
         c.list("lspi.rbf_counts"), c.list("lspi.rbf_widths")};
    if (g.variables.empty())
      for (int i = 0; i < domain.state_dim(); ++i) g.variables.push_back(i);
  } else {
    g = grid_default(domain.name());
    if (!c.list("lspi.rbf_widths").empty()) g.widths = c.list("lspi.rbf_widths");
  }
  std::vector<int> counts;
  double nodes = 1.0;
  for (double x : g.counts) {
    require(x == std::floor(x) && x >= 1 && x <= static_cast<double>(limits::kMaxGridNodes), "lspi.rbf_counts", x, "a positive integer");
    counts.push_back(static_cast<int>(x));
    nodes *= x;
  }
  require(nodes <= static_cast<double>(limits::kMaxGridNodes), "lspi.rbf_counts (their product)", nodes, "at most 1e7 grid nodes (docs/REFERENCE.md, \"Errors, limits and fuzzing\")");
  if (g.widths.empty())
    for (size_t i = 0; i < counts.size() && i < g.low.size() && i < g.high.size(); ++i)
      g.widths.push_back(counts[i] > 1 ? (g.high[i] - g.low[i]) / (counts[i] - 1) : 1.0);
  return {g.variables, vec(g.low), vec(g.high), vec(g.widths), counts};
}

}  // namespace

namespace {
constexpr NameTable<Algorithm, 5> kAlgorithms{{{Algorithm::api_brm, "api_brm"}, {Algorithm::lspi, "lspi"}, {Algorithm::lsbrm, "lsbrm"},
                                              {Algorithm::fqi_extra_trees, "fqi_extra_trees"}, {Algorithm::q_learning, "q_learning"}}};
constexpr NameTable<BasisKind, 5> kBases{{{BasisKind::automatic, "auto"}, {BasisKind::polynomial, "polynomial"}, {BasisKind::rbf_grid, "rbf_grid"},
                                          {BasisKind::grid, "grid"}, {BasisKind::bilinear, "bilinear"}}};
}  // namespace

std::string to_string(Algorithm a) { return name_of(kAlgorithms, a); }

bool runs_offline(Algorithm a) { return a != Algorithm::q_learning; }
bool runs_online(Algorithm a) { return a == Algorithm::api_brm || a == Algorithm::lspi || a == Algorithm::q_learning; }

Algorithm parse_algorithm(const std::string& name) { return parse_name(kAlgorithms, name, "experiment.algorithm"); }

Algorithm algorithm_of(const Config& c) {
  const std::string name = c.string("experiment.algorithm");
  const Method method = experiment_method(c);
  const Algorithm a = parse_algorithm(name);
  if (a == Algorithm::api_brm) return a;
  const bool ok = method == Method::offline ? runs_offline(a) : method == Method::online && runs_online(a);
  if (!ok)
    throw ConfigError("experiment.algorithm = \"" + name + "\" with experiment.method = \"" + to_string(method) + "\": " + name + " runs " +
                      (runs_offline(a) && runs_online(a) ? "offline or online" : runs_offline(a) ? "offline only" : "online only"));
  return a;
}

LspiSettings lspi_settings(const Config& c, Algorithm a) {
  LspiSettings s;
  for (const auto& f : lspi_fields()) f.read(c, s);
  s.fit = a == Algorithm::lsbrm ? LinearFit::bellman_residual : LinearFit::lstd_q;
  s.validate();
  return s;
}

BasisKind parse_basis_kind(const std::string& name) { return parse_name(kBases, name, "lspi.basis"); }

LinearBasis linear_basis(const Config& c, const Domain& domain) {
  BasisKind kind = parse_basis_kind(c.string("lspi.basis"));
  if (kind == BasisKind::automatic) kind = domain.name() == "chain_walk" ? BasisKind::polynomial : BasisKind::rbf_grid;
  if (kind == BasisKind::polynomial) {
    std::vector<int> vars = indices(c.list("lspi.variables"), "lspi.variables", domain.state_dim());
    if (vars.empty()) vars = {0};
    return LinearBasis(std::make_shared<PolynomialBasis>(vars, static_cast<int>(c.integer("lspi.degree"))), domain.num_actions());
  }
  const int na = domain.num_actions();
  const GridSpec g = grid_spec(c, domain);
  if (kind == BasisKind::rbf_grid) return LinearBasis(std::make_shared<RbfGridBasis>(g.variables, g.low, g.high, g.counts, g.widths), na);
  if (kind == BasisKind::bilinear) return LinearBasis(std::make_shared<MultilinearGridBasis>(g.variables, g.low, g.high, g.counts), na);
  return LinearBasis(std::make_shared<GridIndicatorBasis>(g.variables, g.low, g.high, g.counts), na);
}

FqiSettings fqi_settings(const Config& c, int inputs) {
  FqiSettings s;
  for (const auto& f : fqi_fields()) f.read(c, s);
  s.validate(inputs);
  return s;
}

QLearningSettings q_learning_settings(const Config& c) {
  QLearningSettings s;
  for (const auto& f : q_learning_fields()) f.read(c, s);
  s.validate();
  return s;
}

}  // namespace apibrm
