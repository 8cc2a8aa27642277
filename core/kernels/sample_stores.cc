#include "core/kernels/sample_stores.h"

#include <cmath>
#include <stdexcept>

namespace apibrm {

Index BellmanSampleStore::point(const Vector& z) {
  if (z.size() != base_.dim()) throw std::invalid_argument("BellmanSampleStore: point of the wrong dimension");
  std::string key(reinterpret_cast<const char*>(z.data()), sizeof(double) * static_cast<size_t>(z.size()));
  auto [it, inserted] = point_index_.try_emplace(std::move(key), num_points_);
  if (inserted) {
    if (points_.rows() <= num_points_) {
      Matrix grown(std::max<Index>(64, 2 * points_.rows()), base_.dim());
      grown.topRows(num_points_) = points_.topRows(num_points_);
      points_.swap(grown);
    }
    points_.row(num_points_) = z.transpose();
    ++num_points_;
  }
  return it->second;
}

svr::SampleId BellmanSampleStore::insert(const std::vector<std::pair<Vector, double>>& terms) {
  std::vector<std::pair<Index, double>> t;
  for (const auto& [z, c] : terms) {
    const Index u = point(z);
    bool merged = false;
    for (auto& e : t)
      if (e.first == u) { e.second += c; merged = true; }
    if (!merged) t.emplace_back(u, c);
  }
  const svr::SampleId id = next_id_++;
  terms_.emplace(id, std::move(t));
  return id;
}

void BellmanSampleStore::erase(svr::SampleId id) { terms_.erase(id); }

double BellmanSampleStore::bias_coefficient(svr::SampleId id) const {
  double c = 0.0;
  for (const auto& [u, coef] : terms_.at(id)) c += coef;
  return c;
}

void BellmanSampleStore::column(svr::SampleId c, const std::vector<svr::SampleId>& ids, double* out) const {
  // g_u = Σ_k coef_ck κ(z_ck, z_u) over all points, then K̃(i, c) = Σ_l coef_il g_{u_il}.
  const auto& tc = terms_.at(c);
  Vector g = Vector::Zero(num_points_), tmp(num_points_);
  const Matrix pts = points_.topRows(num_points_);
  for (const auto& [u, coef] : tc) {
    base_.row(points_.row(u).transpose(), pts, tmp);
    g += coef * tmp;
  }
  for (size_t k = 0; k < ids.size(); ++k) {
    double s = 0.0;
    for (const auto& [u, coef] : terms_.at(ids[k])) s += coef * g(u);
    out[k] = s;
  }
}

double BellmanSampleStore::entry(svr::SampleId a, svr::SampleId b) const {
  double s = 0.0;
  for (const auto& [u, cu] : terms_.at(a))
    for (const auto& [v, cv] : terms_.at(b)) s += cu * cv * base_(points_.row(u).transpose(), points_.row(v).transpose());
  return s;
}

Vector BellmanSampleStore::point_weights(const std::vector<svr::SampleId>& ids, const Vector& beta) const {
  Vector alpha = Vector::Zero(num_points_);
  for (size_t k = 0; k < ids.size(); ++k) {
    if (beta(static_cast<Index>(k)) == 0.0) continue;
    for (const auto& [u, coef] : terms_.at(ids[k])) alpha(u) += beta(static_cast<Index>(k)) * coef;
  }
  return alpha;
}

double BellmanSampleStore::q_value(const Vector& z, const std::vector<svr::SampleId>& ids, const Vector& beta, double b) const {
  const Vector alpha = point_weights(ids, beta);
  Vector k(num_points_);
  base_.row(z, points_.topRows(num_points_), k);
  return alpha.dot(k) + b;
}

svr::SampleId PointSampleStore::insert(const Vector& x) {
  const svr::SampleId id = next_id_++;
  x_.emplace(id, x);
  return id;
}

void PointSampleStore::column(svr::SampleId c, const std::vector<svr::SampleId>& ids, double* out) const {
  const Vector& xc = x_.at(c);
  for (size_t k = 0; k < ids.size(); ++k) out[k] = std::exp(-gamma_ * (x_.at(ids[k]) - xc).squaredNorm());
}

double PointSampleStore::entry(svr::SampleId a, svr::SampleId b) const {
  return std::exp(-gamma_ * (x_.at(a) - x_.at(b)).squaredNorm());
}

}  // namespace apibrm
