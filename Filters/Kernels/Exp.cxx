#include "Exp.h"

// GCC's function multi-versioning: an AVX2 clone beside the baseline one, picked by an ifunc
// resolver when the library loads. "avx2" does not enable FMA, so the clones round alike.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__ELF__)
#define PCC_EXP_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define PCC_EXP_CLONES
#endif

namespace pcc
{

PCC_EXP_CLONES void ExpBlock(const double* x, double* y, std::size_t n)
{
  for (std::size_t i = 0; i < n; ++i)
  {
    y[i] = ExpOf(x[i]);
  }
}

} // namespace pcc
