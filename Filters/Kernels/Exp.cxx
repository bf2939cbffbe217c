#include "Exp.h"
#include "TargetClones.h"

namespace pcc
{

PCC_AVX2_CLONES void ExpBlock(const double* x, double* y, std::size_t n)
{
  for (std::size_t i = 0; i < n; ++i)
  {
    y[i] = ExpOf(x[i]);
  }
}

} // namespace pcc
