// pcc::ExpBlock against glibc's exp (correctly rounded in all but rare cases), by ulps.
#include "Kernels/Exp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace
{

// The distance in units in the last place between two positive finite doubles.
std::int64_t Ulps(double a, double b)
{
  std::int64_t ia, ib;
  std::memcpy(&ia, &a, sizeof ia);
  std::memcpy(&ib, &b, sizeof ib);
  return ia > ib ? ia - ib : ib - ia;
}

// Largest ulp error over `count` evenly spaced arguments in [low, high], in blocks of odd sizes
// (the vectorized loop's remainder lanes too).
std::int64_t WorstUlps(double low, double high, int count)
{
  std::vector<double> x(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i)
  {
    x[i] = low + (high - low) * i / (count - 1);
  }
  std::vector<double> y(x.size());
  for (std::size_t start = 0, size = 1; start < x.size(); start += size, size = size % 67 + 2)
  {
    pcc::ExpBlock(x.data() + start, y.data() + start, std::min(size, x.size() - start));
  }
  std::int64_t worst = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
  {
    worst = std::max(worst, Ulps(y[i], std::exp(x[i])));
  }
  return worst;
}

TEST(ExpBlock, WithinTwoUlpsOverTheWLOPRange)
{
  // The WLOP kernels' arguments -16 r^2 / h^2 within the cut-off 3h/4.
  EXPECT_LE(WorstUlps(-9.0, 0.0, 1000003), 2);
}

TEST(ExpBlock, WithinTwoUlpsOverTheWholeRange)
{
  EXPECT_LE(WorstUlps(pcc::ExpMinimumArgument, pcc::ExpMaximumArgument, 1000003), 2);
  // Near the ends of the range reduction's intervals: k ln 2 +- ln 2 / 2.
  for (int k = -1000; k <= 1000; k += 37)
  {
    const double middle = (k + 0.5) * std::log(2.0);
    EXPECT_LE(WorstUlps(std::nextafter(middle, -1e300), std::nextafter(middle, 1e300), 3), 2);
  }
}

TEST(ExpBlock, ExactWhereExpIs)
{
  const double x[2] = { 0.0, -0.0 };
  double y[2];
  pcc::ExpBlock(x, y, 2);
  for (double value : y)
  {
    EXPECT_EQ(value, 1.0);
  }
  // In place.
  double z[3] = { -1.0, 1.0, -700.0 };
  pcc::ExpBlock(z, z, 3);
  EXPECT_LE(Ulps(z[0], std::exp(-1.0)), 2);
  EXPECT_LE(Ulps(z[1], std::exp(1.0)), 2);
  EXPECT_LE(Ulps(z[2], std::exp(-700.0)), 2);
}

} // namespace
