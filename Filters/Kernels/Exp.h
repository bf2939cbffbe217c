// The exponential of a block of arguments at once, for the WLOP kernels' theta = exp(-16 r^2 /
// h^2) (Kernels/WLOP.h): one call of glibc's exp per neighbour was 12 % of a consolidation and
// 41 % of a one-iteration WLOP run, most of it the input density (perf, the bench's 200k trefoil
// scan, 1 thread), and a call cannot be vectorized. Here the range reduction and the polynomial are
// plain arithmetic on arrays, which the compiler vectorizes (2 lanes with x86-64's SSE2; 4 in the
// AVX2 clone, chosen at load time on CPUs that have it). Every lane computes the same IEEE
// operations in the same order, and neither version fuses a multiply and an add, so the results are
// the same on every x86-64 CPU. No VTK; ExpBlock's loop is in Exp.cxx, for its clones.
#ifndef pcc_Exp_h
#define pcc_Exp_h

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace pcc
{

/// Arguments of ExpBlock must lie in [ExpMinimumArgument, ExpMaximumArgument]: the results there
/// are normal doubles (or exp(-708) ~ 3e-308), within 2 ulp of the exact value (the test).
constexpr double ExpMinimumArgument = -708.0;
constexpr double ExpMaximumArgument = 709.0;

/**
 * e^x for x in the argument range, as ExpBlock computes it (the same operations, so the same
 * bits): e^x = 2^k e^r with k = round(x / ln 2) and r = x - k ln 2 in [-ln 2 / 2, ln 2 / 2].
 * Adding 1.5 x 2^52 rounds x / ln 2 to an integer held in the low bits of the sum; ln 2 is split
 * in a high part whose product with k is exact and a low part (Cody and Waite), so r is exact to
 * about 2^-60. e^r: the degree-11 polynomial that interpolates it at the Chebyshev nodes of the
 * interval (relative error 4e-18, far below the double rounding of the Horner steps). 2^k: k
 * added to the exponent field of 1.0. Inline for a caller with one or a few arguments (an
 * ExpBlock call costs tens of nanoseconds); for many, ExpBlock is faster.
 */
inline double ExpOf(double x)
{
  constexpr double inverseLn2 = 1.4426950408889634074;
  constexpr double ln2High = 6.93147180369123816490e-01;
  constexpr double ln2Low = 1.90821492927058770002e-10;
  constexpr double shift = 6755399441055744.0;
  const double shifted = x * inverseLn2 + shift;
  const double k = shifted - shift;
  const double r = (x - k * ln2High) - k * ln2Low;
  double p = 2.5110037605963777712e-8;
  p = p * r + 2.7632639639041029749e-7;
  p = p * r + 2.7557240918578969823e-6;
  p = p * r + 0.000024801485482328492419;
  p = p * r + 0.00019841269890047113707;
  p = p * r + 0.0013888888952314774652;
  p = p * r + 0.0083333333333196006109;
  p = p * r + 0.041666666666488095495;
  p = p * r + 0.16666666666666680806;
  p = p * r + 0.50000000000000183855;
  p = p * r + 1.0;
  p = p * r + 1.0;
  std::uint64_t bits;
  std::memcpy(&bits, &shifted, sizeof bits);
  bits = (bits << 52) + 0x3ff0000000000000ULL; // 2^k
  double scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return p * scale;
}

/// y[i] = ExpOf(x[i]) for i < n; x and y may be the same array. Outside the argument range the
/// result is undefined (no clamping: a comparison would keep the loop from vectorizing).
void ExpBlock(const double* x, double* y, std::size_t n);

} // namespace pcc

#endif
