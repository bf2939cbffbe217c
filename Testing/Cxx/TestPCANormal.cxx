// The PCA normal kernel (Kernels/PCANormal.h) on neighbourhoods with a known answer: exact planes
// in any orientation, near and far from the origin; a noisy plane; known eigenvalues; degenerate
// neighbourhoods; and the projection onto the sheet of a two-sided neighbourhood.
#include "Kernels/PCANormal.h"
#include "Kernels/Random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <utility>
#include <vector>

namespace
{

using Vec = std::array<double, 3>;

double Dot(const Vec& a, const Vec& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Vec Cross(const Vec& a, const Vec& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

Vec Normalized(const Vec& a)
{
  const double n = std::sqrt(Dot(a, a));
  return { a[0] / n, a[1] / n, a[2] / n };
}

Vec ToVec(const double* v)
{
  return { v[0], v[1], v[2] };
}

// Sine of the angle between the lines of a and b (unit).
double LineAngle(const Vec& a, const Vec& b)
{
  const Vec c = Cross(a, b);
  return std::sqrt(Dot(c, c));
}

// A uniformly random unit vector.
Vec RandomDirection(pcc::CounterRandom& random)
{
  Vec d;
  double n2 = 0.0;
  do
  {
    for (double& c : d)
    {
      c = random.Gaussian();
    }
    n2 = Dot(d, d);
  } while (n2 < 1e-12);
  return Normalized(d);
}

// An orthonormal basis (u, v) of the plane with unit normal n.
void PlaneBasis(const Vec& n, Vec& u, Vec& v)
{
  const Vec helper = std::abs(n[0]) < 0.9 ? Vec{ 1.0, 0.0, 0.0 } : Vec{ 0.0, 1.0, 0.0 };
  u = Normalized(Cross(n, helper));
  v = Cross(n, u);
}

// `count` points origin + a u + b v + depth n, (a, b) uniform in [-extent, extent]^2 and depth
// Gaussian of deviation sigma, appended to xyz.
void AppendPlanePoints(std::vector<double>& xyz, const Vec& origin, const Vec& n, double extent,
  double sigma, int count, pcc::CounterRandom& random)
{
  Vec u, v;
  PlaneBasis(n, u, v);
  for (int i = 0; i < count; ++i)
  {
    const double a = extent * (2.0 * random.Uniform() - 1.0);
    const double b = extent * (2.0 * random.Uniform() - 1.0);
    const double d = sigma > 0.0 ? sigma * random.Gaussian() : 0.0;
    for (int c = 0; c < 3; ++c)
    {
      xyz.push_back(origin[c] + a * u[c] + b * v[c] + d * n[c]);
    }
  }
}

bool AllFinite(const pcc::PCANormalResult& r)
{
  for (int c = 0; c < 3; ++c)
  {
    if (!std::isfinite(r.Normal[c]) || !std::isfinite(r.Centroid[c]) ||
      !std::isfinite(r.Eigenvalues[c]))
    {
      return false;
    }
  }
  return std::isfinite(r.Confidence);
}

} // namespace

TEST(PCANormal, ExactPlanesInAnyOrientation)
{
  // Near the origin, and 1e6 away with a neighbourhood 1e-2 wide: the error is set by how well
  // the coordinates themselves can hold a plane (1e6 x 1.1e-16 / 1e-2 ~ 1e-8), not by the method.
  struct Case
  {
    double Offset;
    double Extent;
    double Tolerance;
  };
  for (const Case& test : { Case{ 0.0, 1.0, 1e-12 }, Case{ 1e6, 1e-2, 1e-6 } })
  {
    pcc::CounterRandom random(7, 0, static_cast<std::uint64_t>(test.Offset));
    for (int trial = 0; trial < 50; ++trial)
    {
      const Vec n = RandomDirection(random);
      const Vec direction = RandomDirection(random);
      const Vec origin = { test.Offset * direction[0], test.Offset * direction[1],
        test.Offset * direction[2] };
      std::vector<double> xyz;
      AppendPlanePoints(xyz, origin, n, test.Extent, 0.0, 21, random);
      const pcc::PCANormalResult r = pcc::PCANormal(xyz.data(), 21);
      ASSERT_TRUE(r.IsValid()) << "trial " << trial;
      EXPECT_LT(LineAngle(ToVec(r.Normal), n), test.Tolerance) << "trial " << trial;
      EXPECT_NEAR(Dot(ToVec(r.Normal), ToVec(r.Normal)), 1.0, 1e-14);
      EXPECT_GT(r.Confidence, 1.0 - 1e-9);
      EXPECT_LE(r.Confidence, 1.0);
      // The centroid lies on the plane.
      const Vec d = { r.Centroid[0] - origin[0], r.Centroid[1] - origin[1],
        r.Centroid[2] - origin[2] };
      EXPECT_LT(std::abs(Dot(d, n)), 1e-15 * test.Offset + 1e-13);
    }
  }
}

TEST(PCANormal, SignIsCanonical)
{
  // Whatever sign the solver returns, the largest-magnitude component comes out positive.
  pcc::CounterRandom random(11, 0, 0);
  for (int trial = 0; trial < 50; ++trial)
  {
    const Vec n = RandomDirection(random);
    std::vector<double> xyz;
    AppendPlanePoints(xyz, { 0.0, 0.0, 0.0 }, n, 1.0, 0.0, 10, random);
    const pcc::PCANormalResult r = pcc::PCANormal(xyz.data(), 10);
    ASSERT_TRUE(r.IsValid());
    int axis = 0;
    for (int c = 1; c < 3; ++c)
    {
      if (std::abs(n[c]) > std::abs(n[axis]))
      {
        axis = c;
      }
    }
    EXPECT_GT(r.Normal[axis], 0.0);
    EXPECT_GT(Dot(ToVec(r.Normal), n) * (n[axis] > 0.0 ? 1.0 : -1.0), 0.999999);
  }
}

TEST(PCANormal, NoisyPlane)
{
  // 2000 points on [-1, 1]^2 with noise 0.01 along n: the expected angle error is about
  // sigma / (sqrt(1/3) sqrt(N)) = 3.9e-4; the confidence about 1 - 3 sigma^2 / (2/3) = 1 - 4.5e-4.
  pcc::CounterRandom random(3, 0, 0);
  const Vec n = Normalized({ 0.3, -0.5, 0.8 });
  std::vector<double> xyz;
  AppendPlanePoints(xyz, { 10.0, -20.0, 5.0 }, n, 1.0, 0.01, 2000, random);
  const pcc::PCANormalResult r = pcc::PCANormal(xyz.data(), 2000);
  ASSERT_TRUE(r.IsValid());
  EXPECT_LT(LineAngle(ToVec(r.Normal), n), 2e-3);
  EXPECT_NEAR(r.Confidence, 1.0 - 4.5e-4, 1e-4);
  EXPECT_NEAR(r.Eigenvalues[0], 1e-4, 1e-5);
}

TEST(PCANormal, KnownEigenvaluesAndIds)
{
  // The corners of a 2 x 2 square in z = 3, listed through ids with a decoy in between: the
  // covariance is diag(1, 1, 0).
  const std::vector<double> xyz = { -1, -1, 3, 99, 99, 99, 1, -1, 3, 1, 1, 3, -1, 1, 3 };
  const std::vector<std::int64_t> ids = { 0, 2, 3, 4 };
  const pcc::PCANormalResult r = pcc::PCANormal(xyz.data(), ids.data(), ids.size());
  ASSERT_TRUE(r.IsValid());
  EXPECT_NEAR(r.Eigenvalues[0], 0.0, 1e-15);
  EXPECT_NEAR(r.Eigenvalues[1], 1.0, 1e-14);
  EXPECT_NEAR(r.Eigenvalues[2], 1.0, 1e-14);
  EXPECT_NEAR(r.Normal[2], 1.0, 1e-14);
  EXPECT_NEAR(r.Centroid[2], 3.0, 1e-15);
  EXPECT_NEAR(r.Confidence, 1.0, 1e-14);

  // The corners of a cube: isotropic, so valid but with confidence 0.
  std::vector<double> cube;
  for (int i = 0; i < 8; ++i)
  {
    cube.insert(cube.end(), { double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1) });
  }
  const pcc::PCANormalResult blob = pcc::PCANormal(cube.data(), 8);
  ASSERT_TRUE(blob.IsValid());
  EXPECT_NEAR(blob.Confidence, 0.0, 1e-12);
  EXPECT_NEAR(Dot(ToVec(blob.Normal), ToVec(blob.Normal)), 1.0, 1e-12);
}

TEST(PCANormal, DegenerateNeighbourhoodsAreReported)
{
  const std::vector<double> two = { 0, 0, 0, 1, 2, 3 };
  for (std::size_t count : { std::size_t(0), std::size_t(1), std::size_t(2) })
  {
    const pcc::PCANormalResult r = pcc::PCANormal(two.data(), count);
    EXPECT_EQ(r.Status, pcc::PCANormalStatus::TooFewPoints);
    EXPECT_TRUE(AllFinite(r));
    EXPECT_EQ(r.Confidence, 0.0);
    EXPECT_EQ(
      r.Normal[0] * r.Normal[0] + r.Normal[1] * r.Normal[1] + r.Normal[2] * r.Normal[2], 0.0);
  }
  EXPECT_NEAR(pcc::PCANormal(two.data(), 2).Centroid[1], 1.0, 1e-15);

  for (double offset : { 0.0, 1.0, 1e6, -3e12 })
  {
    // Identical points.
    std::vector<double> same;
    for (int i = 0; i < 6; ++i)
    {
      same.insert(same.end(), { offset, 2.0 * offset + 1.0, -offset });
    }
    const pcc::PCANormalResult r = pcc::PCANormal(same.data(), 6);
    EXPECT_EQ(r.Status, pcc::PCANormalStatus::Coincident) << offset;
    EXPECT_TRUE(AllFinite(r));

    // Points on a line (spacing 1e-3 of the offset's scale, or 0.1 at the origin): their values
    // are rounded, so they are collinear only to rounding.
    std::vector<double> line;
    const Vec direction = Normalized({ 1.0, 2.0, -0.5 });
    const double step = offset == 0.0 ? 0.1 : 1e-3 * std::abs(offset);
    for (int i = 0; i < 7; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        line.push_back(offset + i * step * direction[c]);
      }
    }
    const pcc::PCANormalResult l = pcc::PCANormal(line.data(), 7);
    EXPECT_EQ(l.Status, pcc::PCANormalStatus::Collinear) << offset;
    EXPECT_TRUE(AllFinite(l));
    EXPECT_EQ(l.Confidence, 0.0);
  }

  // A strip 1e-4 as wide as it is long is thin but not a line: its normal is defined.
  std::vector<double> strip;
  for (int i = 0; i < 10; ++i)
  {
    strip.insert(strip.end(), { double(i), (i % 2) * 1e-4, 0.0 });
  }
  const pcc::PCANormalResult s = pcc::PCANormal(strip.data(), 10);
  ASSERT_TRUE(s.IsValid());
  EXPECT_NEAR(s.Normal[2], 1.0, 1e-9);
}

namespace
{

// A neighbourhood as a filter sees it: `sheets` (1 or 2) sheets y = s gap + curvature r^2 / 2 +
// noise over a square 5 r_21 wide, `density` points per unit area each; the query is the point of
// sheet 0 nearest the centre, the neighbourhood its 21 nearest points (itself first), `near` its 8
// nearest.
struct Patch
{
  std::vector<double> Points;
  std::vector<int> Ids;
  int Query = 0;
  double SheetLevel(const double* p) const
  {
    return p[1] - this->Curvature * (p[0] * p[0] + p[2] * p[2]) / 2;
  }
  double Curvature = 0.0;
};

Patch MakePatch(
  int sheets, double density, double gap, double sigma, double curvature, std::uint64_t seed)
{
  Patch patch;
  patch.Curvature = curvature;
  pcc::CounterRandom random(seed, 1, 0);
  const double half = 2.5 * std::sqrt(21.0 / (3.141592653589793 * density));
  const int count = static_cast<int>(density * 4.0 * half * half);
  for (int s = 0; s < sheets; ++s)
  {
    for (int i = 0; i < count; ++i)
    {
      const double a = half * (2.0 * random.Uniform() - 1.0);
      const double b = half * (2.0 * random.Uniform() - 1.0);
      const double y = s * gap + curvature * (a * a + b * b) / 2.0 + sigma * random.Gaussian();
      patch.Points.insert(patch.Points.end(), { a, y, b });
    }
  }
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < count; ++i)
  {
    const double* p = &patch.Points[3 * i];
    if (p[0] * p[0] + p[2] * p[2] < best)
    {
      best = p[0] * p[0] + p[2] * p[2];
      patch.Query = i;
    }
  }
  std::vector<std::pair<double, int>> distances;
  const double* q = &patch.Points[3 * patch.Query];
  for (int i = 0; i < static_cast<int>(patch.Points.size() / 3); ++i)
  {
    const double* p = &patch.Points[3 * i];
    distances.emplace_back(
      (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]),
      i);
  }
  std::partial_sort(distances.begin(), distances.begin() + 21, distances.end());
  for (int i = 0; i < 21; ++i)
  {
    patch.Ids.push_back(distances[i].second);
  }
  return patch;
}

struct SheetStatistics
{
  int Trials = 0;
  int TwoSided = 0;
  double WorstTwoSidedTilt = 0.0;   // angle of the normal to the sheets, two-sided fits
  double WorstTwoSidedOffset = 0.0; // distance of the projection from the query's own sheet
  double OffsetSquares = 0.0;       // of all projections
};

SheetStatistics RunPatches(
  int sheets, double density, double gap, double sigma, double curvature, bool useNear)
{
  SheetStatistics stats;
  pcc::SheetScratch scratch;
  for (int trial = 0; trial < 300; ++trial)
  {
    const Patch patch = MakePatch(sheets, density, gap, sigma, curvature, 100 + trial);
    const double* xyz = patch.Points.data();
    const pcc::PCANormalResult pca = pcc::PCANormal(xyz, patch.Ids.data(), 21);
    const pcc::PCANormalResult near = pcc::PCANormal(xyz, patch.Ids.data(), 8);
    const double* query = xyz + 3 * patch.Query;
    const pcc::SheetFitResult sheet =
      pcc::FitSheet(xyz, patch.Ids.data(), 21, pca, query, scratch, useNear ? &near : nullptr);
    const double offset = std::abs(patch.SheetLevel(sheet.Projection));
    ++stats.Trials;
    stats.OffsetSquares += offset * offset;
    if (sheet.TwoSided)
    {
      ++stats.TwoSided;
      stats.WorstTwoSidedTilt =
        std::max(stats.WorstTwoSidedTilt, LineAngle(ToVec(sheet.Normal), { 0.0, 1.0, 0.0 }));
      stats.WorstTwoSidedOffset = std::max(stats.WorstTwoSidedOffset, offset);
    }
  }
  return stats;
}

} // namespace

TEST(PCANormal, SheetOfAPoint)
{
  // An exact plane: residuals are rounding only, never two sheets; the projection is exact.
  {
    pcc::CounterRandom random(5, 0, 0);
    const Vec n = Normalized({ 0.2, 1.0, -0.1 });
    const Vec origin = { 3.0, 4.0, 5.0 };
    std::vector<double> xyz;
    AppendPlanePoints(xyz, origin, n, 0.03, 0.0, 21, random);
    std::vector<int> ids(21);
    for (int i = 0; i < 21; ++i)
    {
      ids[i] = i;
    }
    const pcc::PCANormalResult pca = pcc::PCANormal(xyz.data(), 21);
    pcc::SheetScratch scratch;
    const pcc::SheetFitResult sheet =
      pcc::FitSheet(xyz.data(), ids.data(), 21, pca, xyz.data() + 6, scratch);
    EXPECT_FALSE(sheet.TwoSided);
    EXPECT_EQ(ToVec(sheet.Normal), ToVec(pca.Normal));
    const double* p = sheet.Projection;
    EXPECT_LT(
      std::abs((p[0] - origin[0]) * n[0] + (p[1] - origin[1]) * n[1] + (p[2] - origin[2]) * n[2]),
      1e-14);
  }

  // One noisy flat sheet (the torus scan's noise 0.0039 at its density, 3600 points per unit
  // area): never two-sided, and the projection removes most of the noise (RMS 0.39 sigma
  // measured).
  const SheetStatistics flat = RunPatches(1, 3600, 0.0, 0.0039, 0.0, true);
  EXPECT_EQ(flat.TwoSided, 0);
  EXPECT_LT(std::sqrt(flat.OffsetSquares / flat.Trials), 0.5 * 0.0039);

  // A curved sheet with little noise (radius 0.2, noise 0.0003): the parabolic spread of the
  // residuals can look like two sheets, rarely (1 of 2000 measured).
  const SheetStatistics curved = RunPatches(1, 3600, 0.0, 0.0003, 5.0, true);
  EXPECT_LE(curved.TwoSided, 3);

  // Two sheets 0.02 apart with noise 0.0014 where 21 neighbours span about the gap (9000 points
  // per unit area, a 20k-point plate scan): the PCA axis is often far off (median 0.4 rad). The
  // search from the near plane finds the sheets in 89 % of 2000 cases measured (51 % from the PCA
  // axis alone), with the refitted normal within 0.2 rad and the query on its own sheet.
  const SheetStatistics resolved = RunPatches(2, 9000, 0.02, 0.0014, 0.0, true);
  const SheetStatistics pcaOnly = RunPatches(2, 9000, 0.02, 0.0014, 0.0, false);
  EXPECT_GE(resolved.TwoSided, 0.8 * resolved.Trials);
  EXPECT_LE(pcaOnly.TwoSided, 0.65 * pcaOnly.Trials);
  EXPECT_LT(resolved.WorstTwoSidedTilt, 0.25);
  EXPECT_LT(resolved.WorstTwoSidedOffset, 4 * 0.0014);

  // Sparser (1000 per unit area, a 2k-point plate): 92 % measured.
  const SheetStatistics sparse = RunPatches(2, 1000, 0.02, 0.0014, 0.0, true);
  EXPECT_GE(sparse.TwoSided, 0.85 * sparse.Trials);
  EXPECT_LT(sparse.WorstTwoSidedTilt, 0.1);
  EXPECT_LT(sparse.WorstTwoSidedOffset, 4 * 0.0014);
  std::cout << "two-sided: flat " << flat.TwoSided << ", curved " << curved.TwoSided
            << ", resolved " << resolved.TwoSided << " (PCA axis only " << pcaOnly.TwoSided
            << "), sparse " << sparse.TwoSided << " of 300\n";
}

namespace
{

// Angle in radians between two unit vectors taken as lines (the canonical sign may flip either).
double LineAngleRadians(const Vec& a, const Vec& b)
{
  return std::atan2(LineAngle(a, b), std::abs(Dot(a, b)));
}

// Mean angle error (radians) of the PCA normal and of its quadric refinement at the edge of a
// one-sided patch of the unit sphere: the query at polar angle 0.6 and its `count` neighbours drawn
// uniformly over the half of the geodesic disc of radius `rho` around it that lies towards the
// pole (the scanned side of an open edge), radial noise `sigma`.
struct EdgeErrors
{
  double PCA = 0.0;
  double Quadric = 0.0;
  int Refined = 0;
};

EdgeErrors SphereEdgeErrors(int trials, int count, double rho, double sigma)
{
  const Vec q = { std::sin(0.6), 0.0, std::cos(0.6) };
  const Vec towardsEdge = { std::cos(0.6), 0.0, -std::sin(0.6) }; // increasing polar angle
  const Vec along = { 0.0, 1.0, 0.0 };
  EdgeErrors errors;
  for (int trial = 0; trial < trials; ++trial)
  {
    pcc::CounterRandom random(11, static_cast<std::uint64_t>(trial), 0);
    std::vector<double> xyz(q.begin(), q.end());
    while (static_cast<int>(xyz.size()) < 3 * (count + 1))
    {
      const double s = rho * (2.0 * random.Uniform() - 1.0);
      const double t = rho * (2.0 * random.Uniform() - 1.0);
      const double d = std::sqrt(s * s + t * t);
      if (s > 0.0 || d > rho || d == 0.0)
      {
        continue;
      }
      const double radius = 1.0 + sigma * random.Gaussian();
      for (int c = 0; c < 3; ++c)
      {
        const double direction = (s * towardsEdge[c] + t * along[c]) / d;
        xyz.push_back(radius * (std::cos(d) * q[c] + std::sin(d) * direction));
      }
    }
    std::vector<int> ids(static_cast<std::size_t>(count + 1));
    for (int i = 0; i <= count; ++i)
    {
      ids[i] = i;
    }
    const pcc::PCANormalResult pca = pcc::PCANormal(xyz.data(), ids.data(), ids.size());
    double normal[3] = { pca.Normal[0], pca.Normal[1], pca.Normal[2] };
    errors.Refined += pcc::QuadricNormal(xyz.data(), ids.data(), ids.size(), xyz.data(), normal);
    const Vec truth = Normalized(ToVec(xyz.data()));
    errors.PCA += LineAngleRadians(ToVec(pca.Normal), truth) / trials;
    errors.Quadric += LineAngleRadians(ToVec(normal), truth) / trials;
  }
  return errors;
}

} // namespace

TEST(PCANormal, QuadricNormalOfAnExactQuadric)
{
  // z = 0.3 x^2 + 0.2 x y - 0.1 y^2 + 0.05 x + 0.02 y, sampled only on one side of the query (an
  // open edge), in the frame of the z axis: the height quadric is the surface itself, so its
  // gradient at the query is exact to rounding, while the PCA normal leans towards the points.
  auto height = [](double x, double y)
  { return 0.3 * x * x + 0.2 * x * y - 0.1 * y * y + 0.05 * x + 0.02 * y; };
  const double qx = 0.4;
  const double qy = 0.1;
  std::vector<double> xyz = { qx, qy, height(qx, qy) };
  pcc::CounterRandom random(12, 0, 0);
  while (xyz.size() < 3 * 21)
  {
    const double x = qx - 0.3 * random.Uniform();
    const double y = qy + 0.3 * (2.0 * random.Uniform() - 1.0);
    xyz.insert(xyz.end(), { x, y, height(x, y) });
  }
  std::vector<int> ids(21);
  for (int i = 0; i < 21; ++i)
  {
    ids[i] = i;
  }
  const Vec truth =
    Normalized({ -(0.6 * qx + 0.2 * qy + 0.05), -(0.2 * qx - 0.2 * qy + 0.02), 1.0 });
  double normal[3] = { 0.0, 0.0, 1.0 };
  ASSERT_TRUE(pcc::QuadricNormal(xyz.data(), ids.data(), ids.size(), xyz.data(), normal));
  EXPECT_LT(LineAngleRadians(ToVec(normal), truth), 1e-12);
  EXPECT_NEAR(std::sqrt(Dot(ToVec(normal), ToVec(normal))), 1.0, 1e-15);
  EXPECT_GT(normal[2], 0.0); // canonical sign

  // From the PCA frame (tilted, so the surface is no longer exactly a height quadric in it) the
  // refinement is still far closer than the PCA normal it starts from (0.0018 rad against 0.087
  // measured).
  const pcc::PCANormalResult pca = pcc::PCANormal(xyz.data(), ids.data(), ids.size());
  std::copy_n(pca.Normal, 3, normal);
  ASSERT_TRUE(pcc::QuadricNormal(xyz.data(), ids.data(), ids.size(), xyz.data(), normal));
  const double pcaError = LineAngleRadians(ToVec(pca.Normal), truth);
  const double quadricError = LineAngleRadians(ToVec(normal), truth);
  std::cout << "[ exact quadric ] PCA " << pcaError << " rad, refined from the PCA frame "
            << quadricError << " rad\n";
  EXPECT_GT(pcaError, 0.03);
  EXPECT_LT(quadricError, 0.04 * pcaError);

  // Far from the origin, the same: the fit is centred at the query.
  std::vector<double> shifted = xyz;
  for (std::size_t i = 0; i < shifted.size(); ++i)
  {
    shifted[i] += (i % 3 == 0 ? 1e6 : -2e6);
  }
  double far[3] = { 0.0, 0.0, 1.0 };
  ASSERT_TRUE(pcc::QuadricNormal(shifted.data(), ids.data(), ids.size(), shifted.data(), far));
  EXPECT_LT(LineAngleRadians(ToVec(far), truth), 1e-8);
}

TEST(PCANormal, QuadricNormalAtTheEdgeOfASpherePatch)
{
  // The case the refinement is for: the particles at the open edge of a scanned patch (20
  // neighbours, all on the inner side). Half-disc of geodesic radius 0.2 on the unit sphere (the
  // neighbourhood of a coarse particle set, spacing about 0.1). Measured mean errors over 200
  // patches: exact 4.04 degrees (PCA) against 0.016 (quadric); with radial noise 1 % of the
  // neighbourhood's radius 4.04 against 1.49, the variance of six coefficients from 21 points.
  const EdgeErrors exact = SphereEdgeErrors(200, 20, 0.2, 0.0);
  const EdgeErrors noisy = SphereEdgeErrors(200, 20, 0.2, 0.002);
  std::cout << "[ sphere edge ] mean error (degrees) exact: PCA " << exact.PCA * 180 / M_PI
            << ", quadric " << exact.Quadric * 180 / M_PI << "; noise 0.002: PCA "
            << noisy.PCA * 180 / M_PI << ", quadric " << noisy.Quadric * 180 / M_PI << "\n";
  EXPECT_EQ(exact.Refined, 200);
  EXPECT_EQ(noisy.Refined, 200);
  EXPECT_GT(exact.PCA, 0.05);
  EXPECT_LT(exact.Quadric, 0.01 * exact.PCA);
  EXPECT_LT(noisy.Quadric, 0.5 * noisy.PCA);
}

TEST(PCANormal, QuadricNormalRefusesWhatDoesNotDetermineAQuadric)
{
  const double unchanged[3] = { 0.0, 0.6, 0.8 };
  const double origin[3] = { 0.0, 0.0, 0.0 };
  auto refuses = [&](const std::vector<double>& xyz, const double* query)
  {
    std::vector<int> ids(xyz.size() / 3);
    for (std::size_t i = 0; i < ids.size(); ++i)
    {
      ids[i] = static_cast<int>(i);
    }
    double normal[3] = { unchanged[0], unchanged[1], unchanged[2] };
    const bool refined = pcc::QuadricNormal(xyz.data(), ids.data(), ids.size(), query, normal);
    return !refined && ToVec(normal) == ToVec(unchanged);
  };
  // Too few points (9, well spread over the frame's plane); 10 of the same spread are enough.
  std::vector<double> spread;
  for (int i = 0; i < 10; ++i)
  {
    const double r = 0.1 * (i + 1);
    spread.insert(spread.end(),
      { r * std::cos(2.4 * i), 0.8 * r * std::sin(2.4 * i), -0.6 * r * std::sin(2.4 * i) });
  }
  EXPECT_FALSE(refuses(spread, origin));
  spread.resize(27);
  EXPECT_TRUE(refuses(spread, origin));
  // All at one place away from the query, and all at the query.
  EXPECT_TRUE(refuses(std::vector<double>(3 * 12, 2.5), origin));
  const std::vector<double> at(3 * 12, 2.5);
  EXPECT_TRUE(refuses(at, at.data()));
  // On a line through the query, and on a circle of the frame's plane around it (u^2 + v^2 is
  // constant: the constant and the two squares cannot be told apart).
  std::vector<double> line;
  std::vector<double> circle;
  for (int i = 0; i < 15; ++i)
  {
    line.insert(line.end(), { 0.1 * i, 0.0, 0.0 });
    circle.insert(
      circle.end(), { std::cos(0.4 * i), 0.8 * std::sin(0.4 * i), -0.6 * std::sin(0.4 * i) });
  }
  EXPECT_TRUE(refuses(line, origin));
  EXPECT_TRUE(refuses(circle, origin));
}
