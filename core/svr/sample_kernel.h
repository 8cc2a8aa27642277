// Kernel access for solvers whose sample set changes (the incremental SVR): samples are named by
// stable ids handed out by a store, and the solver asks for kernel columns over the ids it holds.
#pragma once

#include <cstdint>
#include <vector>

#include "core/types.h"

namespace apibrm::svr {

using SampleId = std::uint64_t;

class SampleKernel {
 public:
  virtual ~SampleKernel() = default;
  // K(ids[k], c) for every k, written into out (size ids.size()).
  virtual void column(SampleId c, const std::vector<SampleId>& ids, double* out) const = 0;
  virtual double entry(SampleId a, SampleId b) const = 0;
};

}  // namespace apibrm::svr
