// The exponential of a block of arguments at once, for the WLOP kernels' theta = exp(-16 r^2 /
// h^2) (Kernels/WLOP.h): one call of glibc's exp per neighbour was 12 % of a consolidation and
// 41 % of a one-iteration WLOP run, most of it the input density (perf, the bench's 200k trefoil
// scan, 1 thread), and a call cannot be vectorized. Here the range reduction and the polynomial are
// plain arithmetic on arrays, which the compiler vectorizes (2 lanes with x86-64's SSE2; 4 in the
// AVX2 clone, chosen at load time on CPUs that have it). Every lane computes the same IEEE
// operations in the same order, and neither version fuses a multiply and an add, so the results are
// the same on every x86-64 CPU. Header-only interface, no VTK; the body is in Exp.cxx.
#ifndef pcc_Exp_h
#define pcc_Exp_h

#include <cstddef>

namespace pcc
{

/// Arguments of ExpBlock must lie in [ExpMinimumArgument, ExpMaximumArgument]: the results there
/// are normal doubles (or exp(-708) ~ 3e-308), within 2 ulp of the exact value (the test).
constexpr double ExpMinimumArgument = -708.0;
constexpr double ExpMaximumArgument = 709.0;

/// y[i] = e^x[i] for i < n; x and y may be the same array. Outside the argument range the
/// result is undefined (no clamping: a comparison would keep the loop from vectorizing).
void ExpBlock(const double* x, double* y, std::size_t n);

} // namespace pcc

#endif
