// The stated limits on every size read from a file, a config key or a flag (docs/REFERENCE.md, "Errors, limits and fuzzing"), so
// that a claimed size is refused with an error naming it instead of an allocation that fails, a
// count that wraps or an int that overflows. Each is far above what the thesis' experiments need
// (its largest data set is the bicycle's 50 000 transitions of 500 s at 0.01 s).
#pragma once

namespace apibrm::limits {

// Any integer config key or integer flag: |value| ≤ 10⁹ (it then fits an int).
constexpr long kMaxInteger = 1'000'000'000L;
// Samples of a data set: transitions collected (sampling.episodes × sampling.steps, online.steps) or
// read (transitions.csv), rows of a LIBSVM file or of a check-mixing CSV.
constexpr long kMaxSamples = 100'000'000L;
// Dimensions: a LIBSVM feature index, the columns of a CSV file.
constexpr long kMaxDimension = 1'000'000L;
// Nodes of a grid: the product of lspi.rbf_counts (the basis functions per action), of
// evaluation.grid_counts and output.slice_counts, of `apibrm reference --nodes`.
constexpr long kMaxGridNodes = 10'000'000L;
// Episodes of one evaluation (the grid's points × evaluation.runs): each is kept until the score
// is reduced in order.
constexpr long kMaxEpisodes = 10'000'000L;
// Threads of the parallel parts (--threads, threads=) and runs at a time of a sweep (--jobs).
constexpr int kMaxThreads = 1024;
// Entries of a dense matrix built from a file (LIBSVM's dense features, a precomputed kernel):
// 10⁹ doubles, 8 GB.
constexpr long kMaxDenseEntries = 1'000'000'000L;

}  // namespace apibrm::limits
