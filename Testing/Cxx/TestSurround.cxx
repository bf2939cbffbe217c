// pcc::Surrounded and pcc::WidestEmptyArc (Kernels/Surround.h) on point sets whose answer is
// known: a hole's centre, a point past a straight rim, the other sheet of a thin part, data off
// the plane, the direction a front faces.
#include "Kernels/Surround.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace
{

// Points with unit normals, offered to the test all at once (a superset of the ball, as the
// grids' candidates are).
struct Cloud
{
  std::vector<double> Points;
  std::vector<double> Normals;

  void Add(double x, double y, double z, double nz)
  {
    Points.insert(Points.end(), { x, y, z });
    Normals.insert(Normals.end(), { 0.0, 0.0, nz });
  }
  // Every point is a candidate, as BucketedPoints::Near would give a superset.
  auto Near() const
  {
    return [this](auto&& f)
    {
      for (std::size_t i = 0; i < this->Points.size() / 3; ++i)
      {
        f(static_cast<std::int64_t>(i), &this->Points[3 * i]);
      }
    };
  }
  bool Surrounds(const double x[3], const double n[3], const pcc::SurroundOptions& options) const
  {
    return pcc::Surrounded(x, n, this->Near(), this->Normals.data(), options);
  }
  double WidestEmptyArc(const double x[3], const double n[3], const pcc::SurroundOptions& options,
    double middle[3]) const
  {
    return pcc::WidestEmptyArc(x, n, this->Near(), this->Normals.data(), options, middle);
  }
};

// A grid of spacing 0.05 on z = `z` (normals along +z or -z) where keep(x, y) holds.
template<class Keep>
void AddGrid(Cloud& cloud, double z, double nz, Keep&& keep)
{
  for (int i = -60; i <= 60; ++i)
  {
    for (int j = -60; j <= 60; ++j)
    {
      const double x = 0.05 * i;
      const double y = 0.05 * j;
      if (keep(x, y))
      {
        cloud.Add(x, y, z, nz);
      }
    }
  }
}

pcc::SurroundOptions Options()
{
  pcc::SurroundOptions options;
  options.Radius = 2.0;
  options.MaxElevationTan = 1.0;
  options.MinNormalDot = 0.5;
  options.MaxEmptyAngle = 160.0 * 3.14159265358979323846 / 180.0;
  return options;
}

const double Up[3] = { 0.0, 0.0, 1.0 };

} // namespace

TEST(Surround, TheCentreOfAHoleIsSurrounded)
{
  Cloud annulus;
  AddGrid(annulus, 0.0, 1.0, [](double x, double y) { return std::hypot(x, y) > 1.0; });
  const double centre[3] = { 0.0, 0.0, 0.0 };
  EXPECT_TRUE(annulus.Surrounds(centre, Up, Options()));
  // The hole is wider than the radius: nothing within it.
  pcc::SurroundOptions small = Options();
  small.Radius = 0.9;
  EXPECT_FALSE(annulus.Surrounds(centre, Up, small));
}

TEST(Surround, APointPastAStraightRimIsNot)
{
  Cloud half;
  AddGrid(half, 0.0, 1.0, [](double, double y) { return y < 0.0; });
  const double past[3] = { 0.0, 0.1, 0.0 };
  EXPECT_FALSE(half.Surrounds(past, Up, Options()));
  // A notch 1 wide: the data on three sides leave an empty arc of about 30 degrees.
  Cloud notch;
  AddGrid(notch, 0.0, 1.0, [](double x, double y) { return y < 0.0 || std::abs(x) > 0.5; });
  EXPECT_TRUE(notch.Surrounds(past, Up, Options()));
  // The nearest row is 0.15 away: the data cover 2 acos(0.075) = 171 degrees within the radius,
  // an empty arc of 189 (counted in whole sectors of 5 degrees, at most 10 less).
  pcc::SurroundOptions wide = Options();
  wide.MaxEmptyAngle = 195.0 * 3.14159265358979323846 / 180.0;
  EXPECT_TRUE(half.Surrounds(past, Up, wide));
}

TEST(Surround, TheOtherSheetOfAThinPartDoesNotCount)
{
  // A thin plate: its upper sheet ends at y = 0, its lower sheet (0.04 below, facing down)
  // reaches everywhere.
  Cloud plate;
  AddGrid(plate, 0.0, 1.0, [](double, double y) { return y < 0.0; });
  AddGrid(plate, -0.04, -1.0, [](double, double) { return true; });
  const double past[3] = { 0.0, 0.1, 0.0 };
  EXPECT_FALSE(plate.Surrounds(past, Up, Options()));
  // Facing the same way it would count.
  Cloud sameWay;
  AddGrid(sameWay, 0.0, 1.0, [](double, double y) { return y < 0.0; });
  AddGrid(sameWay, -0.04, 1.0, [](double, double) { return true; });
  EXPECT_TRUE(sameWay.Surrounds(past, Up, Options()));
}

TEST(Surround, DataFarOffThePlaneDoNotCount)
{
  // The far side of the hole lies 1.5 above the plane: steeper than 45 degrees within the radius.
  Cloud steps;
  AddGrid(steps, 0.0, 1.0, [](double, double y) { return y < -0.5; });
  AddGrid(steps, 1.5, 1.0, [](double, double y) { return y > 0.5; });
  const double middle[3] = { 0.0, 0.0, 0.0 };
  EXPECT_FALSE(steps.Surrounds(middle, Up, Options()));
  pcc::SurroundOptions steep = Options();
  steep.MaxElevationTan = 2.0;
  EXPECT_TRUE(steps.Surrounds(middle, Up, steep));
}

TEST(Surround, TheWidestEmptyArcFacesAwayFromTheData)
{
  constexpr double Degree = 3.14159265358979323846 / 180.0;
  // Data on the side x < 0 of a point 0.1 past their rim (x = 0 is empty): the empty arc is
  // 2 (90 + asin(0.05)) = 186 degrees wide within the radius (counted in whole sectors of 5
  // degrees, at most 10 less), and it faces +x, for any rotation of the rim.
  for (const double turn : { 0.0, 30.0, 135.0, 250.0 })
  {
    const double c = std::cos(turn * Degree);
    const double s = std::sin(turn * Degree);
    Cloud half;
    AddGrid(half, 0.0, 1.0, [&](double x, double y) { return c * x + s * y < -0.1; });
    const double past[3] = { 0.0, 0.0, 0.0 };
    double middle[3];
    const double arc = half.WidestEmptyArc(past, Up, Options(), middle);
    EXPECT_GE(arc, 176.0 * Degree) << turn;
    EXPECT_LE(arc, 186.0 * Degree) << turn;
    EXPECT_GT(middle[0] * c + middle[1] * s, std::cos(5.0 * Degree)) << turn;
    EXPECT_NEAR(middle[2], 0.0, 1e-12);
    EXPECT_NEAR(std::hypot(middle[0], middle[1]), 1.0, 1e-12);
  }
  // All around: no arc wider than a sector or two. Nothing: every direction, and no middle.
  Cloud full;
  AddGrid(full, 0.0, 1.0, [](double, double) { return true; });
  const double centre[3] = { 0.0, 0.0, 0.0 };
  double middle[3];
  EXPECT_LE(full.WidestEmptyArc(centre, Up, Options(), middle), 10.0 * Degree);
  const Cloud none;
  EXPECT_NEAR(none.WidestEmptyArc(centre, Up, Options(), middle), 360.0 * Degree, 1e-12);
  EXPECT_EQ(std::hypot(middle[0], std::hypot(middle[1], middle[2])), 0.0);
}
