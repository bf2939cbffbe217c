#include "Exp.h"

#include <cstdint>
#include <cstring>

// GCC's function multi-versioning: an AVX2 clone beside the baseline one, picked by an ifunc
// resolver when the library loads. "avx2" does not enable FMA, so the clones round alike.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__ELF__)
#define PCC_EXP_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define PCC_EXP_CLONES
#endif

namespace pcc
{

namespace
{

std::uint64_t Bits(double x)
{
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return bits;
}

double FromBits(std::uint64_t bits)
{
  double x;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}

} // namespace

PCC_EXP_CLONES void ExpBlock(const double* x, double* y, std::size_t n)
{
  // e^x = 2^k e^r with k = round(x / ln 2) and r = x - k ln 2 in [-ln 2 / 2, ln 2 / 2]. Adding
  // 1.5 x 2^52 rounds x / ln 2 to an integer held in the low bits of the sum; ln 2 is split in
  // a high part whose product with k is exact and a low part (Cody and Waite), so r is exact to
  // about 2^-60. e^r: the degree-11 polynomial that interpolates it at the Chebyshev nodes of the
  // interval (relative error 4e-18, far below the double rounding of the Horner steps).
  // 2^k: k added to the exponent field of 1.0.
  constexpr double inverseLn2 = 1.4426950408889634074;
  constexpr double ln2High = 6.93147180369123816490e-01;
  constexpr double ln2Low = 1.90821492927058770002e-10;
  constexpr double shift = 6755399441055744.0;
  constexpr double c2 = 0.50000000000000183855;
  constexpr double c3 = 0.16666666666666680806;
  constexpr double c4 = 0.041666666666488095495;
  constexpr double c5 = 0.0083333333333196006109;
  constexpr double c6 = 0.0013888888952314774652;
  constexpr double c7 = 0.00019841269890047113707;
  constexpr double c8 = 0.000024801485482328492419;
  constexpr double c9 = 2.7557240918578969823e-6;
  constexpr double c10 = 2.7632639639041029749e-7;
  constexpr double c11 = 2.5110037605963777712e-8;
  for (std::size_t i = 0; i < n; ++i)
  {
    const double shifted = x[i] * inverseLn2 + shift;
    const double k = shifted - shift;
    const double r = (x[i] - k * ln2High) - k * ln2Low;
    double p = c11;
    p = p * r + c10;
    p = p * r + c9;
    p = p * r + c8;
    p = p * r + c7;
    p = p * r + c6;
    p = p * r + c5;
    p = p * r + c4;
    p = p * r + c3;
    p = p * r + c2;
    p = p * r + 1.0;
    p = p * r + 1.0;
    y[i] = p * FromBits((Bits(shifted) << 52) + Bits(1.0));
  }
}

} // namespace pcc
