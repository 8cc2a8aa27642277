// Checkpoints of the online solvers (online_svr.h): every member a later operation reads, bit for
// bit. The exact solver's R and stored S columns keep their capacity (the same strides), its LRU
// column cache its order and its columns (they are extended entry by entry, so a column computed
// afresh could differ in its last bits).
#include "core/svr/decomposition.h"
#include "core/svr/incremental.h"

namespace apibrm::svr {

void IncrementalSvr::save(ArchiveWriter& a) const {
  a.put(id_);
  a.put(r_);
  a.put(c_);
  a.put(C_);
  a.put(beta_);
  a.put(h_);
  a.put(set_);
  a.put(side_);
  a.put(s_pos_);
  a.put(s_index_);
  a.put(scol_);
  a.put(Rbuf_);
  for (const long v : {static_cast<long>(rn_), changes_since_refactor_, checks_, operations_, steps_, zero_steps_}) a.put(v);
  a.put(b_);
  a.put(status_);
  a.put(static_cast<std::uint64_t>(cache_.size()));
  for (const auto& [id, col] : cache_) {
    a.put(id);
    a.put(col);
  }
  a.put(cache_hits_);
  a.put(cache_misses_);
}

void IncrementalSvr::restore(ArchiveReader& a) {
  id_ = a.get_vector<SampleId>();
  r_ = a.get_vector<double>();
  c_ = a.get_vector<double>();
  C_ = a.get_vector<double>();
  beta_ = a.get_vector<double>();
  h_ = a.get_vector<double>();
  set_ = a.get_vector<signed char>();
  side_ = a.get_vector<signed char>();
  s_pos_ = a.get_vector<Index>();
  s_index_ = a.get_vector<Index>();
  scol_ = a.get_matrix();
  Rbuf_ = a.get_matrix();
  rn_ = a.get<long>();
  for (long* v : {&changes_since_refactor_, &checks_, &operations_, &steps_, &zero_steps_}) *v = a.get<long>();
  b_ = a.get<double>();
  status_ = a.get<Status>();
  pos_.clear();
  for (size_t p = 0; p < id_.size(); ++p) pos_[id_[p]] = static_cast<Index>(p);
  cache_.clear();
  cache_index_.clear();
  const auto n = a.get<std::uint64_t>();
  for (std::uint64_t i = 0; i < n; ++i) {
    const SampleId id = a.get<SampleId>();
    cache_.emplace_back(id, a.get_vector<double>());
    cache_index_[id] = std::prev(cache_.end());
  }
  cache_hits_ = a.get<std::size_t>();
  cache_misses_ = a.get<std::size_t>();
}

void DecompositionSvr::save(ArchiveWriter& a) const {
  a.put(id_);
  a.put(r_);
  a.put(c_);
  a.put(C_);
  a.put(beta_);
  a.put(f_);
  a.put(stale_);
  a.put(b_);
  a.put(rounds_);
  a.put(status_);
}

void DecompositionSvr::restore(ArchiveReader& a) {
  id_ = a.get_vector<SampleId>();
  r_ = a.get_vector<double>();
  c_ = a.get_vector<double>();
  C_ = a.get_vector<double>();
  beta_ = a.get_vector<double>();
  f_ = a.get_vector<double>();
  stale_ = a.get_vector<char>();
  b_ = a.get<double>();
  rounds_ = a.get<long>();
  status_ = a.get<Status>();
  pos_.clear();
  for (size_t p = 0; p < id_.size(); ++p) pos_[id_[p]] = static_cast<Index>(p);
}

}  // namespace apibrm::svr
