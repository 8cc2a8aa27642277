// Does a sample path look stationary? (thesis Assumption 4.2 takes the path stationary; check
// mixing's episodes restart from the initial law, which the behaviour chain's stationary law need
// not be.) A sign-flip test that the first and second halves of the path's pieces have one marginal:
//   pieces   the episodes when there are at least kMinPieces of them (independent of each other),
//            else every segment cut into consecutive pieces, kMinPieces in all (nearly independent
//            when a piece is much longer than the mixing time);
//   d_s      the histogram of the symbols in piece s's first half minus that of its second half
//            (each a distribution over the symbols);
//   T        ‖Σ_s d_s‖²;  under H₀ (one marginal throughout) the d_s have mean 0 and, taken as
//            symmetric, flipping their signs leaves the law of T unchanged; p = (1 + #{T* ≥ T})/(1 + B)
//            over B sign flips drawn from the seed.
// The size is nominal when the pieces are independent and d_s symmetric; pieces of one path that
// mix slowly make it too small (a rejection then says "looks non-stationary", not more).
//   requires: symbols ≥ 0; segments inside [0, symbols.size()), each of length ≥ 2; flips ≥ 1.
//   ensures:  p in (0, 1]; the same p for the same seed.
#pragma once

#include <cstdint>
#include <vector>

namespace apibrm::theory {

struct PathSegment {
  long start, length;
};

struct StationarityTest {
  double statistic = 0.0, p_value = 1.0;
  long pieces = 0;
  bool episodes = false;  // the pieces are the episodes (else cut from the segments)
};

constexpr long kMinPieces = 20;

StationarityTest test_stationarity(const std::vector<long>& symbols, const std::vector<PathSegment>& segments, int flips,
                                   std::uint64_t seed);

}  // namespace apibrm::theory
