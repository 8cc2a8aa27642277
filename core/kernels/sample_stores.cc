#include "core/kernels/sample_stores.h"

#include <cmath>
#include <stdexcept>

namespace apibrm {


svr::SampleId BellmanSampleStore::insert(const std::vector<std::pair<Vector, double>>& terms) {
  std::vector<std::pair<Index, double>> t;
  for (const auto& [z, c] : terms) {
    const Index u = points_.index(z);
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
  Vector g = Vector::Zero(points_.size()), tmp(points_.size());
  const Matrix pts = points_.storage().topRows(points_.size());
  for (const auto& [u, coef] : tc) {
    base_.row(points_.storage().row(u).transpose(), pts, tmp);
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
    for (const auto& [v, cv] : terms_.at(b)) s += cu * cv * base_(points_.storage().row(u).transpose(), points_.storage().row(v).transpose());
  return s;
}

Vector BellmanSampleStore::point_weights(const std::vector<svr::SampleId>& ids, const Vector& beta) const {
  Vector alpha = Vector::Zero(points_.size());
  for (size_t k = 0; k < ids.size(); ++k) {
    if (beta(static_cast<Index>(k)) == 0.0) continue;
    for (const auto& [u, coef] : terms_.at(ids[k])) alpha(u) += beta(static_cast<Index>(k)) * coef;
  }
  return alpha;
}

double BellmanSampleStore::q_value(const Vector& z, const std::vector<svr::SampleId>& ids, const Vector& beta, double b) const {
  const Vector alpha = point_weights(ids, beta);
  Vector k(points_.size());
  base_.row(z, points_.storage().topRows(points_.size()), k);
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
