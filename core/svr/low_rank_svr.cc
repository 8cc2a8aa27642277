// The low-rank online solver: Nyström basis + warm-started primal Newton (low_rank_svr.h).
#include "core/svr/low_rank_svr.h"

#include <algorithm>
#include <stdexcept>

namespace apibrm::svr {

LowRankSvr::LowRankSvr(const BellmanSampleStore& store, const ProblemSettings& problem, const LowRankSettings& settings)
    : store_(store),
      settings_(settings),
      basis_(store.base(), settings.rank, settings.pivot_tolerance),
      primal_(problem.use_bias, EpsDeltaLoss{problem.epsilon, settings.primal.delta_for(problem.epsilon)}, settings.primal) {
  problem.validate();
  settings.validate(problem.epsilon);
}

LowRankSvr::Pending* LowRankSvr::pending(SampleId id) {
  for (Pending& p : pending_)
    if (p.id == id) return &p;
  return nullptr;
}

void LowRankSvr::add(SampleId id, double target, double bias_coef, double box) {
  check_sample_data(target, bias_coef, box);
  if (slot_.count(id) || pending(id)) throw std::logic_error("LowRankSvr::add: sample id " + std::to_string(id) + " is already present");
  pending_.push_back({id, target, bias_coef, box, -1});
  ++arrivals_;
}

void LowRankSvr::update_bound(SampleId id, double box) {
  if (Pending* p = pending(id)) {
    p->box = box;
    return;
  }
  primal_.set_box(slot_.at(id), box);
}

void LowRankSvr::replace(SampleId old_id, SampleId new_id, double target, double bias_coef, double box) {
  ++arrivals_;
  if (Pending* p = pending(old_id)) {
    *p = {new_id, target, bias_coef, box, p->slot};
    if (p->slot >= 0) ids_[static_cast<size_t>(p->slot)] = new_id;
  } else {
    const Index slot = slot_.at(old_id);
    pending_.push_back({new_id, target, bias_coef, box, slot});
    ids_[static_cast<size_t>(slot)] = new_id;
  }
  if (const auto it = slot_.find(old_id); it != slot_.end()) {
    const Index slot = it->second;
    slot_.erase(it);
    slot_[new_id] = slot;
  }
}

Index LowRankSvr::size() const {
  Index fresh = 0;
  for (const Pending& p : pending_) fresh += p.slot < 0 ? 1 : 0;
  return static_cast<Index>(ids_.size()) + fresh;
}

Vector LowRankSvr::coordinates(SampleId id) const {
  Vector coords;
  basis_.extend_coordinates(store_.points(), store_.terms(id), 0, coords);
  return coords;
}

void LowRankSvr::take_pending() {
  for (const Pending& p : pending_) {
    const Vector psi = coordinates(p.id);
    if (p.slot >= 0) {
      primal_.set(p.slot, psi, p.target, p.bias_coef, p.box);
    } else {
      const Index slot = primal_.add(psi, p.target, p.bias_coef, p.box);
      ids_.push_back(p.id);
      slot_[p.id] = slot;
    }
  }
  pending_.clear();
}

void LowRankSvr::grow_basis() {
  const Index points = store_.num_points();
  if (points == seen_points_) return;
  const Matrix candidates = store_.points().middleRows(seen_points_, points - seen_points_);
  seen_points_ = points;
  const Index from = basis_.rank();
  if (basis_.select(candidates).empty()) return;
  const Index k = basis_.rank() - from, n = primal_.size();
  Matrix columns(n, k);
  const Matrix old = primal_.coordinates();
  for (Index t = 0; t < n; ++t) {
    Vector coords = old.row(t).transpose();
    basis_.extend_coordinates(store_.points(), store_.terms(ids_[static_cast<size_t>(t)]), from, coords);
    columns.row(t) = coords.tail(k).transpose();
  }
  for (Index j = 0; j < k; ++j) primal_.add_basis(columns.col(j));
}

// The samples' points, each once, as candidates; the new basis's coordinates of Q̂ (α on the old
// landmarks) and of every sample.
void LowRankSvr::reselect() {
  std::vector<Index> used;
  for (const SampleId id : ids_)
    for (const auto& [u, coef] : store_.terms(id)) used.push_back(u);
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  Matrix candidates(static_cast<Index>(used.size()), store_.points().cols());
  for (size_t i = 0; i < used.size(); ++i) candidates.row(static_cast<Index>(i)) = store_.points().row(used[i]);
  NystromBasis fresh(store_.base(), settings_.rank, settings_.pivot_tolerance);
  fresh.select(candidates);
  const Vector alpha = basis_.point_weights(primal_.theta());
  std::vector<std::pair<Index, double>> q_terms;
  for (Index j = 0; j < alpha.size(); ++j) q_terms.emplace_back(j, alpha(j));
  Vector theta;
  fresh.extend_coordinates(basis_.landmarks(), q_terms, 0, theta);
  Matrix psi(primal_.size(), fresh.rank());
  Vector coords;
  for (Index t = 0; t < psi.rows(); ++t) {
    fresh.extend_coordinates(store_.points(), store_.terms(ids_[static_cast<size_t>(t)]), 0, coords);
    psi.row(t) = coords.transpose();
  }
  basis_ = std::move(fresh);
  primal_.reset_basis(psi, theta);
}

void LowRankSvr::settle() {
  take_pending();
  grow_basis();
  if (settings_.landmarks == LandmarkRule::reselect && basis_.rank() >= settings_.rank) {
    if (reselect_at_ == 0) {
      reselect_at_ = 2 * arrivals_;
    } else if (arrivals_ >= reselect_at_) {
      reselect();
      reselect_at_ = 2 * arrivals_;
    }
  }
  primal_.solve(iterations_);
}

void LowRankSvr::load(const std::vector<SampleId>& ids, const Vector& target, const Vector& bias_coef, const Vector& box,
                      const Vector& beta, double b) {
  if (!ids_.empty() || !pending_.empty()) throw std::logic_error("LowRankSvr::load: the solver must be empty");
  for (size_t t = 0; t < ids.size(); ++t) {
    const auto i = static_cast<Index>(t);
    add(ids[t], target(i), bias_coef(i), box(i));
  }
  grow_basis();   // the landmarks first: the samples then get every coordinate at once
  take_pending();
  // θ = Σ_t β_t ψ_t: the batch solution's w projected on the basis.
  primal_.set_point(primal_.coordinates().transpose() * beta, b);
}

bool LowRankSvr::expansion(Matrix& points, Vector& alpha) const {
  points = basis_.landmarks();
  alpha = basis_.point_weights(primal_.theta());
  return true;
}

void LowRankSvr::save(ArchiveWriter& a) const {
  basis_.save(a);
  primal_.save(a);
  a.put(ids_);
  a.put(static_cast<std::uint64_t>(pending_.size()));
  for (const Pending& p : pending_) {
    a.put(p.id);
    a.put(p.target);
    a.put(p.bias_coef);
    a.put(p.box);
    a.put(p.slot);
  }
  a.put(seen_points_);
  a.put(iterations_);
  a.put(arrivals_);
  a.put(reselect_at_);
}

void LowRankSvr::restore(ArchiveReader& a) {
  basis_.restore(a);
  primal_.restore(a);
  ids_ = a.get_vector<SampleId>();
  slot_.clear();
  for (size_t t = 0; t < ids_.size(); ++t) slot_[ids_[t]] = static_cast<Index>(t);
  pending_.clear();
  const auto n = a.get<std::uint64_t>();
  for (std::uint64_t i = 0; i < n; ++i) {
    Pending p{};
    p.id = a.get<SampleId>();
    p.target = a.get<double>();
    p.bias_coef = a.get<double>();
    p.box = a.get<double>();
    p.slot = a.get<Index>();
    pending_.push_back(p);
  }
  seen_points_ = a.get<Index>();
  iterations_ = a.get<long>();
  arrivals_ = a.get<long>();
  reselect_at_ = a.get<long>();
}

}  // namespace apibrm::svr
