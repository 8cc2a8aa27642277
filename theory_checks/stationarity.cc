#include "theory_checks/stationarity.h"

#include <algorithm>
#include <random>
#include <stdexcept>

#include "core/types.h"

namespace apibrm::theory {

namespace {

// The pieces: the segments themselves when there are enough, else each segment cut into pieces of
// about total / kMinPieces steps (at least 2).
std::vector<PathSegment> pieces_of(const std::vector<PathSegment>& segments, bool& episodes) {
  episodes = static_cast<long>(segments.size()) >= kMinPieces;
  if (episodes) return segments;
  long total = 0;
  for (const PathSegment& s : segments) total += s.length;
  const long len = std::max<long>(2, total / kMinPieces);
  std::vector<PathSegment> out;
  for (const PathSegment& s : segments)
    for (long t = s.start; t + len <= s.start + s.length; t += len) out.push_back({t, len});
  return out;
}

}  // namespace

StationarityTest test_stationarity(const std::vector<long>& symbols, const std::vector<PathSegment>& segments, int flips,
                                   std::uint64_t seed) {
  if (flips < 1) throw std::invalid_argument("test_stationarity: flips >= 1");
  long k = 1;
  for (long s : symbols) k = std::max(k, s + 1);
  StationarityTest test;
  const std::vector<PathSegment> pieces = pieces_of(segments, test.episodes);
  test.pieces = static_cast<long>(pieces.size());
  if (pieces.size() < 2) return test;
  Matrix d = Matrix::Zero(k, static_cast<Index>(pieces.size()));  // column s: d_s
  for (size_t s = 0; s < pieces.size(); ++s) {
    const long half = pieces[s].length / 2, start = pieces[s].start;
    for (long t = start; t < start + half; ++t) d(symbols[static_cast<size_t>(t)], static_cast<Index>(s)) += 1.0 / static_cast<double>(half);
    const long rest = pieces[s].length - half;
    for (long t = start + half; t < start + pieces[s].length; ++t)
      d(symbols[static_cast<size_t>(t)], static_cast<Index>(s)) -= 1.0 / static_cast<double>(rest);
  }
  test.statistic = d.rowwise().sum().squaredNorm();
  Rng rng(seed);
  std::bernoulli_distribution sign(0.5);
  long above = 0;
  Vector flip(d.cols());
  for (int b = 0; b < flips; ++b) {
    for (Index s = 0; s < flip.size(); ++s) flip(s) = sign(rng) ? 1.0 : -1.0;
    if ((d * flip).squaredNorm() >= test.statistic) ++above;
  }
  test.p_value = static_cast<double>(1 + above) / static_cast<double>(1 + flips);
  return test;
}

}  // namespace apibrm::theory
