#include "core/kernels/fast_exp.h"

namespace apibrm {

__attribute__((target_clones("avx512f", "avx2", "default")))
void exp_neg_array(const double* d, double* out, long n) {
  for (long k = 0; k < n; ++k) out[k] = exp_neg(d[k]);
}

}  // namespace apibrm
