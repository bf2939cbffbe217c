// The APSS kernel (Kernels/APSS.h): the closed-form algebraic-sphere fit on exact spheres (any
// radius and centre, far from the origin too), planes, a noisy sphere and degenerate
// neighbourhoods, and the projection of off-surface points by iterated fit and project; the
// height-quadric alternative on a tube, a plane and degenerate neighbourhoods; the general
// algebraic quadric (Kernels/AlgebraicQuadric.h) on a tube seen from two sides, a sphere, a plane
// and degenerate neighbourhoods.
#include "Kernels/APSS.h"
#include "Kernels/AlgebraicQuadric.h"
#include "Kernels/Random.h"
#include "Kernels/WLOP.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

namespace
{

constexpr double Pi = 3.14159265358979323846;

struct OrientedPoints
{
  std::vector<double> Points;
  std::vector<double> Normals;
  std::vector<int> Ids; // 0 .. n-1

  void Add(const double p[3], const double n[3])
  {
    this->Points.insert(this->Points.end(), p, p + 3);
    this->Normals.insert(this->Normals.end(), n, n + 3);
    this->Ids.push_back(static_cast<int>(this->Ids.size()));
  }
};

// A uniformly random unit vector within `maxAngle` of the unit `axis`.
void DirectionInCap(pcc::CounterRandom& random, const double axis[3], double maxAngle, double d[3])
{
  // A frame (axis, u, v).
  const double helper[3] = { std::abs(axis[0]) < 0.9 ? 1.0 : 0.0,
    std::abs(axis[0]) < 0.9 ? 0.0 : 1.0, 0.0 };
  double u[3] = { axis[1] * helper[2] - axis[2] * helper[1],
    axis[2] * helper[0] - axis[0] * helper[2], axis[0] * helper[1] - axis[1] * helper[0] };
  const double un = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (double& c : u)
  {
    c /= un;
  }
  const double v[3] = { axis[1] * u[2] - axis[2] * u[1], axis[2] * u[0] - axis[0] * u[2],
    axis[0] * u[1] - axis[1] * u[0] };
  // Uniform in area: cos(theta) uniform in [cos(maxAngle), 1].
  const double cosTheta = 1.0 - random.Uniform() * (1.0 - std::cos(maxAngle));
  const double sinTheta = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
  const double phi = 2.0 * Pi * random.Uniform();
  for (int c = 0; c < 3; ++c)
  {
    d[c] = cosTheta * axis[c] + sinTheta * (std::cos(phi) * u[c] + std::sin(phi) * v[c]);
  }
}

// n points of the sphere (centre, radius) within `capAngle` of direction `axis`, with outward
// (sign +1) or inward (-1) normals.
OrientedPoints SphereCap(const double center[3], double radius, const double axis[3],
  double capAngle, int n, double sign, std::uint64_t seed)
{
  OrientedPoints cloud;
  for (int i = 0; i < n; ++i)
  {
    pcc::CounterRandom random(seed, 0, static_cast<std::uint64_t>(i));
    double d[3];
    DirectionInCap(random, axis, capAngle, d);
    const double p[3] = { center[0] + radius * d[0], center[1] + radius * d[1],
      center[2] + radius * d[2] };
    const double normal[3] = { sign * d[0], sign * d[1], sign * d[2] };
    cloud.Add(p, normal);
  }
  return cloud;
}

double Distance(const double a[3], const double b[3])
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

void ExpectFinite(const pcc::APSSFitResult& fit)
{
  const double values[] = { fit.Uc, fit.Ul[0], fit.Ul[1], fit.Ul[2], fit.Uq, fit.Center[0],
    fit.Center[1], fit.Center[2], fit.Radius, fit.Point[0], fit.Point[1], fit.Point[2],
    fit.Normal[0], fit.Normal[1], fit.Normal[2] };
  for (double v : values)
  {
    EXPECT_TRUE(std::isfinite(v));
  }
}

// Every point of `cloud` as the fit's candidates (its weights drop the far ones).
pcc::IdNeighbors<int> All(const OrientedPoints& cloud)
{
  return pcc::Neighbors(cloud.Points.data(), cloud.Ids.data(), cloud.Ids.size());
}

// The same candidates wherever the projection is (for APSSProject).
auto AllPoints(const OrientedPoints& cloud)
{
  return [&cloud](const double*) { return All(cloud); };
}

} // namespace

TEST(APSS, Weight)
{
  EXPECT_EQ(pcc::APSSWeight(0.0, 4.0), 1.0);
  EXPECT_DOUBLE_EQ(pcc::APSSWeight(1.0, 4.0), std::pow(0.75, 4));
  EXPECT_EQ(pcc::APSSWeight(4.0, 4.0), 0.0);
  EXPECT_EQ(pcc::APSSWeight(9.0, 4.0), 0.0);
}

TEST(APSS, ExactSpheresAnyRadiusAnyCentre)
{
  struct Case
  {
    double Center[3];
    double Radius;
  };
  const Case cases[] = {
    { { 0.0, 0.0, 0.0 }, 1.0 },
    { { 0.3, -0.2, 0.1 }, 1e-3 },
    { { -40.0, 25.0, 3.0 }, 1e3 },
    { { 1e4, -2e4, 5e3 }, 2.5 },
    { { 1e4, 1e4, 1e4 }, 0.1 },
  };
  const double axes[][3] = { { 0.0, 0.0, 1.0 }, { 0.6, 0.0, -0.8 }, { 0.0, -1.0, 0.0 } };
  int seed = 1;
  for (const Case& test : cases)
  {
    for (const double* axis : axes)
    {
      for (double capAngle : { 0.15, 0.6, Pi })
      {
        for (double sign : { 1.0, -1.0 })
        {
          const OrientedPoints cloud =
            SphereCap(test.Center, test.Radius, axis, capAngle, 200, sign, seed++);
          // Query on the sphere at the cap's centre, and off it by a tenth of the radius; the
          // support covers the whole cap.
          for (double offset : { 0.0, 0.1 })
          {
            double q[3];
            for (int c = 0; c < 3; ++c)
            {
              q[c] = test.Center[c] + (1.0 + offset) * test.Radius * axis[c];
            }
            const double h = 2.5 * test.Radius;
            const pcc::APSSFitResult fit = pcc::APSSFit(q, All(cloud), cloud.Normals.data(), h);
            ASSERT_EQ(fit.Shape, pcc::APSSShape::Sphere)
              << "R " << test.Radius << " cap " << capAngle;
            EXPECT_EQ(fit.Degeneracy, pcc::APSSDegeneracy::None);
            EXPECT_EQ(fit.NumberOfPoints, 200);
            EXPECT_LT(Distance(fit.Center, test.Center), 1e-9 * test.Radius)
              << "R " << test.Radius << " cap " << capAngle << " sign " << sign;
            EXPECT_NEAR(fit.Radius, sign * test.Radius, 1e-9 * test.Radius)
              << "cap " << capAngle << " sign " << sign;
            // The normal at a surface point is radial, oriented as the input normals.
            double normal[3];
            ASSERT_TRUE(fit.GetNormal(&cloud.Points[0], normal));
            for (int c = 0; c < 3; ++c)
            {
              EXPECT_NEAR(normal[c], cloud.Normals[c], 1e-9);
            }
          }
        }
      }
    }
  }
}

TEST(APSS, PlanesGivePlanes)
{
  // Tilted planes through a point far from the origin, sampled on a jittered grid.
  const double normals[][3] = { { 0.0, 0.0, 1.0 }, { 0.48, -0.6, 0.64 }, { -1.0, 0.0, 0.0 } };
  for (const double* n : normals)
  {
    for (double far : { 0.0, 1e4 })
    {
      const double origin[3] = { far + 0.25, -far, 0.5 * far };
      const double helper[3] = { std::abs(n[0]) < 0.9 ? 1.0 : 0.0, std::abs(n[0]) < 0.9 ? 0.0 : 1.0,
        0.0 };
      double u[3] = { n[1] * helper[2] - n[2] * helper[1], n[2] * helper[0] - n[0] * helper[2],
        n[0] * helper[1] - n[1] * helper[0] };
      const double un = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      for (double& c : u)
      {
        c /= un;
      }
      const double v[3] = { n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2],
        n[0] * u[1] - n[1] * u[0] };
      OrientedPoints cloud;
      for (int i = 0; i < 15; ++i)
      {
        for (int j = 0; j < 15; ++j)
        {
          pcc::CounterRandom random(3, 0, static_cast<std::uint64_t>(15 * i + j));
          const double a = 0.1 * (i - 7 + 0.3 * random.Uniform(-1.0, 1.0));
          const double b = 0.1 * (j - 7 + 0.3 * random.Uniform(-1.0, 1.0));
          const double p[3] = { origin[0] + a * u[0] + b * v[0], origin[1] + a * u[1] + b * v[1],
            origin[2] + a * u[2] + b * v[2] };
          cloud.Add(p, n);
        }
      }
      const double q[3] = { origin[0] + 0.05 * n[0], origin[1] + 0.05 * n[1],
        origin[2] + 0.05 * n[2] };
      const pcc::APSSFitResult fit = pcc::APSSFit(q, All(cloud), cloud.Normals.data(), 1.0);
      ASSERT_EQ(fit.Shape, pcc::APSSShape::Plane) << "far " << far << " Uq " << fit.Uq;
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_NEAR(fit.Normal[c], n[c], 1e-12);
      }
      const double offset = (fit.Point[0] - origin[0]) * n[0] + (fit.Point[1] - origin[1]) * n[1] +
        (fit.Point[2] - origin[2]) * n[2];
      EXPECT_NEAR(offset, 0.0, 1e-9);
      // The field is the signed distance; the projection lands on the plane.
      EXPECT_NEAR(fit.Value(q), 0.05, 1e-9);
      double z[3];
      ASSERT_TRUE(fit.Project(q, z));
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_NEAR(z[c], origin[c], 1e-9);
      }
    }
  }
}

TEST(APSS, NoisySphereWithinTheNoise)
{
  // Unit sphere, a 60-degree cap of 2000 points with radial noise sigma = 0.01 and normals tilted
  // by about 0.01 rad.
  const double sigma = 0.01;
  const double center[3] = { 2.0, -1.0, 0.5 };
  const double axis[3] = { 0.0, 0.0, 1.0 };
  OrientedPoints cloud;
  for (int i = 0; i < 2000; ++i)
  {
    pcc::CounterRandom random(17, 0, static_cast<std::uint64_t>(i));
    double d[3];
    DirectionInCap(random, axis, Pi / 3.0, d);
    const double r = 1.0 + sigma * random.Gaussian();
    const double p[3] = { center[0] + r * d[0], center[1] + r * d[1], center[2] + r * d[2] };
    double n[3];
    for (int c = 0; c < 3; ++c)
    {
      n[c] = d[c] + sigma * random.Gaussian();
    }
    const double nn = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double& c : n)
    {
      c /= nn;
    }
    cloud.Add(p, n);
  }
  const double q[3] = { center[0], center[1], center[2] + 1.0 };
  const pcc::APSSFitResult fit = pcc::APSSFit(q, All(cloud), cloud.Normals.data(), 1.5);
  ASSERT_EQ(fit.Shape, pcc::APSSShape::Sphere);
  std::cout << "noisy sphere: centre error " << Distance(fit.Center, center) << ", radius error "
            << fit.Radius - 1.0 << " (sigma " << sigma << ")\n";
  EXPECT_LT(Distance(fit.Center, center), sigma);
  EXPECT_NEAR(fit.Radius, 1.0, sigma);
}

TEST(APSS, DegenerateNeighbourhoodsAreReported)
{
  const double up[3] = { 0.0, 0.0, 1.0 };
  const double q[3] = { 0.0, 0.0, 0.0 };
  const auto check =
    [&](const OrientedPoints& cloud, double h, pcc::APSSDegeneracy expected, const char* what)
  {
    const pcc::APSSFitResult fit = pcc::APSSFit(q, All(cloud), cloud.Normals.data(), h);
    EXPECT_EQ(fit.Shape, pcc::APSSShape::Degenerate) << what;
    EXPECT_EQ(fit.Degeneracy, expected) << what;
    EXPECT_FALSE(fit.IsValid()) << what;
    ExpectFinite(fit);
    double y[3];
    EXPECT_FALSE(fit.Project(q, y)) << what;
    EXPECT_FALSE(fit.GetNormal(q, y)) << what;
    EXPECT_EQ(fit.Value(q), 0.0) << what;
  };

  check(OrientedPoints(), 1.0, pcc::APSSDegeneracy::TooFewPoints, "empty");
  OrientedPoints two;
  const double a[3] = { 0.1, 0.0, 0.0 };
  const double b[3] = { 0.0, 0.1, 0.0 };
  two.Add(a, up);
  two.Add(b, up);
  check(two, 1.0, pcc::APSSDegeneracy::TooFewPoints, "two points");

  // Points beyond the support get no weight.
  OrientedPoints far;
  for (int i = 0; i < 10; ++i)
  {
    const double p[3] = { 2.0 + 0.1 * i, 0.1 * (i % 3), 0.0 };
    far.Add(p, up);
  }
  check(far, 1.0, pcc::APSSDegeneracy::TooFewPoints, "outside the support");

  OrientedPoints identical;
  for (int i = 0; i < 10; ++i)
  {
    const double p[3] = { 0.3, -0.2, 0.1 };
    identical.Add(p, up);
  }
  check(identical, 1.0, pcc::APSSDegeneracy::Coincident, "identical");

  OrientedPoints collinear;
  for (int i = 0; i < 10; ++i)
  {
    const double p[3] = { 0.05 * i, 0.1 * 0.05 * i, -0.02 * i };
    const double n[3] = { 0.0, 0.6, 0.8 };
    collinear.Add(p, n);
  }
  check(collinear, 1.0, pcc::APSSDegeneracy::Collinear, "collinear");

  // A flat patch where every point appears twice, with opposite normals: they cancel.
  OrientedPoints cancelling;
  for (int i = 0; i < 16; ++i)
  {
    const double p[3] = { 0.1 * (i % 4), 0.1 * (i / 4), 0.0 };
    const double down[3] = { 0.0, 0.0, -1.0 };
    cancelling.Add(p, up);
    cancelling.Add(p, down);
  }
  check(cancelling, 1.0, pcc::APSSDegeneracy::CancellingNormals, "cancelling normals");

  // A NaN normal within the support.
  OrientedPoints nanNormal = SphereCap(q, 0.5, up, 0.5, 20, 1.0, 5);
  nanNormal.Normals[4] = std::numeric_limits<double>::quiet_NaN();
  const double onSphere[3] = { 0.0, 0.0, 0.5 };
  pcc::APSSFitResult fit = pcc::APSSFit(onSphere, All(nanNormal), nanNormal.Normals.data(), 1.0);
  EXPECT_EQ(fit.Shape, pcc::APSSShape::Degenerate);
  EXPECT_EQ(fit.Degeneracy, pcc::APSSDegeneracy::NotFinite);
  ExpectFinite(fit);

  // A NaN coordinate is at no finite distance: it gets no weight, the others still fit.
  OrientedPoints nanPoint = SphereCap(q, 0.5, up, 0.5, 20, 1.0, 5);
  nanPoint.Points[4] = std::numeric_limits<double>::quiet_NaN();
  fit = pcc::APSSFit(onSphere, All(nanPoint), nanPoint.Normals.data(), 1.0);
  EXPECT_EQ(fit.Shape, pcc::APSSShape::Sphere);
  EXPECT_EQ(fit.NumberOfPoints, 19);
  EXPECT_NEAR(fit.Radius, 0.5, 1e-12);
  ExpectFinite(fit);
}

TEST(APSS, ProjectionLandsOnTheSphere)
{
  const double center[3] = { 1e4, 3.0, -2.0 };
  const double radius = 0.7;
  const double axis[3] = { 0.0, 0.0, 1.0 };
  const OrientedPoints cloud = SphereCap(center, radius, axis, Pi, 1000, 1.0, 23);
  for (int i = 0; i < 50; ++i)
  {
    pcc::CounterRandom random(29, 0, static_cast<std::uint64_t>(i));
    double d[3];
    DirectionInCap(random, axis, Pi, d);
    const double r = radius * random.Uniform(0.7, 1.3);
    const double x[3] = { center[0] + r * d[0], center[1] + r * d[1], center[2] + r * d[2] };
    double y[3];
    pcc::APSSFitResult last;
    ASSERT_TRUE(pcc::APSSProject(
      x, cloud.Normals.data(), AllPoints(cloud), 0.5 * radius, 10, 1e-14, y, &last));
    EXPECT_NEAR(Distance(y, center), radius, 1e-9 * radius);
    // Along the radius: the closest point.
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR((y[c] - center[c]) / radius, d[c], 1e-9);
    }
    EXPECT_EQ(last.Shape, pcc::APSSShape::Sphere);
  }
}

TEST(APSS, ProjectionOntoACurvedNonSphericalSurface)
{
  // An ellipsoid (semi-axes 1, 0.8, 0.6) densely sampled with its true normals: the APSS, made of
  // local spheres, stays within a small fraction of the support of the surface.
  OrientedPoints cloud;
  const double axes[3] = { 1.0, 0.8, 0.6 };
  const int n = 20000;
  for (int i = 0; i < n; ++i)
  {
    // Fibonacci directions mapped onto the ellipsoid.
    const double z = 1.0 - (2.0 * i + 1.0) / n;
    const double rho = std::sqrt(1.0 - z * z);
    const double phi = i * Pi * (3.0 - std::sqrt(5.0));
    const double d[3] = { rho * std::cos(phi), rho * std::sin(phi), z };
    const double p[3] = { axes[0] * d[0], axes[1] * d[1], axes[2] * d[2] };
    double normal[3] = { d[0] / axes[0], d[1] / axes[1], d[2] / axes[2] };
    const double nn =
      std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
    for (double& c : normal)
    {
      c /= nn;
    }
    cloud.Add(p, normal);
  }
  // Level-set value F(x) = |x / axes| - 1 ~ the relative distance off the surface.
  const auto offSurface = [&](const double x[3])
  {
    return std::sqrt(x[0] * x[0] / (axes[0] * axes[0]) + x[1] * x[1] / (axes[1] * axes[1]) +
             x[2] * x[2] / (axes[2] * axes[2])) -
      1.0;
  };
  const double h = 0.1;
  double worst = 0.0;
  for (int i = 0; i < 40; ++i)
  {
    pcc::CounterRandom random(31, 0, static_cast<std::uint64_t>(i));
    const double axis[3] = { 0.0, 0.0, 1.0 };
    double d[3];
    DirectionInCap(random, axis, Pi, d);
    const double scale = random.Uniform(0.97, 1.03);
    const double x[3] = { scale * axes[0] * d[0], scale * axes[1] * d[1], scale * axes[2] * d[2] };
    double y[3];
    ASSERT_TRUE(pcc::APSSProject(x, cloud.Normals.data(), AllPoints(cloud), h, 20, 1e-12, y));
    worst = std::max(worst, std::abs(offSurface(y)));
    // A fixed point: projecting again barely moves it.
    double z[3];
    ASSERT_TRUE(pcc::APSSProject(y, cloud.Normals.data(), AllPoints(cloud), h, 1, 0.0, z));
    EXPECT_LT(Distance(y, z), 1e-6 * h);
  }
  std::cout << "ellipsoid: largest |F| after projection " << worst << " (h " << h << ")\n";
  EXPECT_LT(worst, 1e-3);
}

TEST(APSS, ProjectionReportsFailureAndKeepsThePoint)
{
  OrientedPoints identical;
  const double up[3] = { 0.0, 0.0, 1.0 };
  for (int i = 0; i < 10; ++i)
  {
    const double p[3] = { 0.0, 0.0, 0.0 };
    identical.Add(p, up);
  }
  const double x[3] = { 0.1, 0.2, 0.3 };
  double y[3] = { -1.0, -1.0, -1.0 };
  pcc::APSSFitResult last;
  EXPECT_FALSE(
    pcc::APSSProject(x, identical.Normals.data(), AllPoints(identical), 1.0, 3, 0.0, y, &last));
  EXPECT_EQ(last.Degeneracy, pcc::APSSDegeneracy::Coincident);
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_EQ(y[c], x[c]);
  }

  // At the centre of a sphere the projection and the normal are undefined.
  pcc::APSSFitResult sphere;
  sphere.Shape = pcc::APSSShape::Sphere;
  sphere.Degeneracy = pcc::APSSDegeneracy::None;
  sphere.Uq = 0.5;
  sphere.Uc = -0.5;
  sphere.Radius = 1.0;
  const double center[3] = { 0.0, 0.0, 0.0 };
  double z[3] = { 7.0, 7.0, 7.0 };
  EXPECT_FALSE(sphere.Project(center, z));
  EXPECT_FALSE(sphere.GetNormal(center, z));
  EXPECT_EQ(z[0], 7.0);
  const double onIt[3] = { 0.0, 0.0, 2.0 };
  ASSERT_TRUE(sphere.Project(onIt, z));
  EXPECT_EQ(z[2], 1.0);
}

TEST(APSS, ConfidenceWeighsThePoints)
{
  // Two interleaved parallel layers 0.2 apart, normals up. With equal weights the sphere's and
  // the quadric's surfaces lie between them; with the upper layer's confidence 1e-6 a projection
  // lands on the lower layer; scaling every confidence by one factor changes nothing.
  OrientedPoints layers;
  std::vector<double> confidence;
  std::vector<double> scaled;
  const double up[3] = { 0.0, 0.0, 1.0 };
  for (int i = -5; i <= 5; ++i)
  {
    for (int j = -5; j <= 5; ++j)
    {
      for (int layer = 0; layer < 2; ++layer)
      {
        const double p[3] = { 0.1 * i + 0.05 * layer, 0.1 * j + 0.05 * layer, 0.2 * layer };
        layers.Add(p, up);
        confidence.push_back(layer == 0 ? 1.0 : 1e-6);
        scaled.push_back(0.01 * confidence.back());
      }
    }
  }
  const double x[3] = { 0.02, -0.03, 0.5 };
  const double h = 1.0;
  double y[3];
  double normal[3];
  ASSERT_TRUE(pcc::APSSProject(x, layers.Normals.data(), AllPoints(layers), h, 5, 0.0, y));
  EXPECT_GT(y[2], 0.05);
  EXPECT_LT(y[2], 0.15);
  ASSERT_TRUE(
    pcc::APSSQuadricProject(x, layers.Normals.data(), AllPoints(layers), h, 3, 0.0, y, normal));
  EXPECT_GT(y[2], 0.05);
  EXPECT_LT(y[2], 0.15);

  const pcc::APSSPoints trusted(layers.Normals.data(), confidence.data());
  const pcc::APSSPoints trustedScaled(layers.Normals.data(), scaled.data());
  double z[3];
  ASSERT_TRUE(pcc::APSSProject(x, trusted, AllPoints(layers), h, 5, 0.0, y));
  ASSERT_TRUE(pcc::APSSProject(x, trustedScaled, AllPoints(layers), h, 5, 0.0, z));
  EXPECT_NEAR(y[2], 0.0, 1e-5);
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(y[c], z[c], 1e-12);
  }
  ASSERT_TRUE(pcc::APSSQuadricProject(x, trusted, AllPoints(layers), h, 3, 0.0, y, normal));
  ASSERT_TRUE(pcc::APSSQuadricProject(x, trustedScaled, AllPoints(layers), h, 3, 0.0, z, normal));
  EXPECT_NEAR(y[2], 0.0, 1e-5);
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(y[c], z[c], 1e-12);
  }
}

TEST(APSSQuadric, KeepsBothCurvaturesOfATube)
{
  // Exact points and normals of a cylinder of radius 0.25 about the x axis, h = 0.2 (the
  // trefoil's tube): queries off the surface, inside the points and 0.3 h beyond the edge of a
  // half-tube (points with y > 0 only, as at a hole's front), land on the cylinder to the height
  // quadric's second order; the sphere cannot, having one curvature. Measured: quadric 2.6e-4,
  // sphere 1.2e-2 off; normals within 0.015.
  const double radius = 0.25;
  const double h = 0.2;
  OrientedPoints cloud;
  for (int i = -30; i <= 30; ++i)
  {
    for (int j = 0; j < 64; ++j)
    {
      const double phi = 2.0 * Pi * j / 64.0;
      if (std::cos(phi) < 0.0)
      {
        continue;
      }
      const double p[3] = { 0.02 * i, radius * std::cos(phi), radius * std::sin(phi) };
      const double n[3] = { 0.0, std::cos(phi), std::sin(phi) };
      cloud.Add(p, n);
    }
  }
  double worstQuadric = 0.0;
  double worstSphere = 0.0;
  double worstNormal = 0.0;
  for (int k = 0; k < 40; ++k)
  {
    pcc::CounterRandom random(47, 0, static_cast<std::uint64_t>(k));
    // Around the half-tube and up to 0.3 h past its edges (phi = +-90 degrees).
    const double phi = random.Uniform(-0.5 * Pi - 0.3 * h / radius, 0.5 * Pi + 0.3 * h / radius);
    const double r = radius * random.Uniform(0.9, 1.1);
    const double x[3] = { random.Uniform(-0.2, 0.2), r * std::cos(phi), r * std::sin(phi) };
    double y[3];
    double normal[3];
    ASSERT_TRUE(
      pcc::APSSQuadricProject(x, cloud.Normals.data(), AllPoints(cloud), h, 5, 0.0, y, normal));
    const double off = std::hypot(y[1], y[2]) - radius;
    worstQuadric = std::max(worstQuadric, std::abs(off));
    const double truth[3] = { 0.0, y[1] / (radius + off), y[2] / (radius + off) };
    worstNormal = std::max(worstNormal, Distance(normal, truth));
    double z[3];
    ASSERT_TRUE(pcc::APSSProject(x, cloud.Normals.data(), AllPoints(cloud), h, 5, 0.0, z));
    worstSphere = std::max(worstSphere, std::abs(std::hypot(z[1], z[2]) - radius));
  }
  std::cout << "tube: largest distance off after projection, quadric " << worstQuadric
            << ", sphere " << worstSphere << "; normal error " << worstNormal << "\n";
  EXPECT_LT(worstQuadric, 2e-3 * radius);
  EXPECT_LT(worstNormal, 0.03);
  EXPECT_GT(worstSphere, 10.0 * worstQuadric);
}

TEST(APSSQuadric, ProjectionStopsOnceAMoveIsWithinTheTolerance)
{
  // A point 0.05 above an exact unit sphere cap: the first projection moves it about 0.05, the
  // second by far less. The tolerance decides how many fits run, and stopping early gives
  // exactly the result of that many iterations.
  const double center[3] = { 0.0, 0.0, 0.0 };
  const double axis[3] = { 0.0, 0.0, 1.0 };
  const OrientedPoints cloud = SphereCap(center, 1.0, axis, 40.0 * Pi / 180.0, 2000, 1.0, 53);
  const double h = 0.3;
  const double x[3] = { 0.01, -0.02, 1.05 };
  int fits = 0;
  const auto counted = [&](const double*)
  {
    ++fits;
    return All(cloud);
  };
  const auto project = [&](int iterations, double tolerance, double y[3])
  {
    fits = 0;
    double normal[3];
    EXPECT_TRUE(pcc::APSSQuadricProject(
      x, cloud.Normals.data(), counted, h, iterations, tolerance, y, normal));
    return fits;
  };
  double once[3], twice[3], all[3], stopped[3];
  EXPECT_EQ(project(1, 0.0, once), 1);
  EXPECT_EQ(project(2, 0.0, twice), 2);
  EXPECT_EQ(project(5, 0.0, all), 5);
  EXPECT_GT(Distance(x, once), 0.04);
  EXPECT_LT(Distance(once, twice), 1e-3);
  EXPECT_EQ(project(5, 1.0, stopped), 1);
  EXPECT_TRUE(std::equal(stopped, stopped + 3, once));
  EXPECT_EQ(project(5, 0.01, stopped), 2);
  EXPECT_TRUE(std::equal(stopped, stopped + 3, twice));
}

TEST(APSSQuadric, PlaneAndDegenerateNeighbourhoods)
{
  // A tilted plane far from the origin: the foot is the orthogonal projection, the normal exact.
  const double normal[3] = { 0.0, 0.6, 0.8 };
  const double origin[3] = { 1e4, -2e3, 5e2 };
  OrientedPoints plane;
  for (int i = -5; i <= 5; ++i)
  {
    for (int j = -5; j <= 5; ++j)
    {
      const double p[3] = { origin[0] + 0.1 * i, origin[1] + 0.08 * j, origin[2] - 0.06 * j };
      plane.Add(p, normal);
    }
  }
  const double x[3] = { origin[0] + 0.05, origin[1] + 0.1 + 0.03, origin[2] - 0.075 + 0.04 };
  const pcc::APSSQuadricFitResult fit =
    pcc::APSSQuadricFit(x, All(plane), plane.Normals.data(), 1.0);
  ASSERT_TRUE(fit.Valid);
  const double height = (x[0] - origin[0]) * normal[0] + (x[1] - origin[1]) * normal[1] +
    (x[2] - origin[2]) * normal[2];
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(fit.Foot[c], x[c] - height * normal[c], 1e-9);
    EXPECT_NEAR(fit.Normal[c], normal[c], 1e-9);
  }
  // Too few points, points on a line, and nothing within h: no fit, the point kept.
  OrientedPoints three;
  OrientedPoints line;
  for (int i = 0; i < 10; ++i)
  {
    const double p[3] = { 0.1 * i, 0.0, 0.0 };
    const double up[3] = { 0.0, 0.0, 1.0 };
    line.Add(p, up);
    if (i < pcc::APSSQuadricMinimumPoints - 1)
    {
      three.Add(p, up);
    }
  }
  const double q[3] = { 0.3, 0.01, 0.02 };
  EXPECT_FALSE(pcc::APSSQuadricFit(q, All(three), three.Normals.data(), 2.0).Valid);
  EXPECT_FALSE(pcc::APSSQuadricFit(q, All(line), line.Normals.data(), 2.0).Valid);
  EXPECT_FALSE(pcc::APSSQuadricFit(q, All(line), line.Normals.data(), 1e-3).Valid);
  double y[3] = { -1.0, -1.0, -1.0 };
  double n[3];
  EXPECT_FALSE(pcc::APSSQuadricProject(q, line.Normals.data(), AllPoints(line), 2.0, 3, 0.0, y, n));
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_EQ(y[c], q[c]);
  }
}

namespace
{
// Points of the cylinder of radius 0.25 about the x axis, |x| <= 0.6, seen from above and below
// only (|sin(phi)| > 0.6: a two-view scan's missed bands at the sides), outward normals;
// positions and normals perturbed by `noise` and 10 x `noise` (Gaussian).
OrientedPoints TubeSeenFromTwoSides(double noise, std::uint64_t seed)
{
  OrientedPoints cloud;
  for (int i = -30; i <= 30; ++i)
  {
    for (int j = 0; j < 64; ++j)
    {
      const double phi = 2.0 * Pi * j / 64.0;
      if (std::abs(std::sin(phi)) <= 0.6)
      {
        continue;
      }
      pcc::CounterRandom random(seed, 0, static_cast<std::uint64_t>(cloud.Ids.size()));
      const double r = 0.25 + noise * random.Gaussian();
      const double p[3] = { 0.02 * i, r * std::cos(phi), r * std::sin(phi) };
      double n[3] = { 10.0 * noise * random.Gaussian(),
        std::cos(phi) + 10.0 * noise * random.Gaussian(),
        std::sin(phi) + 10.0 * noise * random.Gaussian() };
      const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (double& c : n)
      {
        c /= length;
      }
      cloud.Add(p, n);
    }
  }
  return cloud;
}

// The largest distance off the tube of the projections of 40 points in its missed bands (up to
// 20 % of the radius off it), whether all of them projected, and the largest fit residual.
double WorstOffTheTube(const OrientedPoints& cloud, double support, bool& all, double& residual)
{
  all = true;
  residual = 0.0;
  double worst = 0.0;
  for (int k = 0; k < 40; ++k)
  {
    pcc::CounterRandom random(59, 0, static_cast<std::uint64_t>(k));
    const double phi = (k % 2 ? Pi : 0.0) + random.Uniform(-0.6, 0.6);
    const double r = 0.25 * random.Uniform(0.8, 1.2);
    const double x[3] = { random.Uniform(-0.2, 0.2), r * std::cos(phi), r * std::sin(phi) };
    const pcc::AlgebraicQuadricResult fit =
      pcc::AlgebraicQuadricFit(x, All(cloud), cloud.Normals.data(), support);
    double y[3];
    double normal[3];
    if (!fit.Project(x, y, normal))
    {
      all = false;
      continue;
    }
    residual = std::max(residual, fit.Residual);
    worst = std::max(worst, std::abs(std::hypot(y[1], y[2]) - 0.25));
    // The normal is the tube's, outwards.
    const double radial = std::hypot(y[1], y[2]);
    EXPECT_GT(normal[1] * y[1] / radial + normal[2] * y[2] / radial, 0.99);
  }
  return worst;
}
} // namespace

TEST(AlgebraicQuadric, ClosesATubeFromItsTwoScannedSides)
{
  // The consolidation's far-particle projection on the case it is for: a tube (radius 0.25, the
  // trefoil's) whose sides no view saw, fitted over 0.8 (4 h for h = 0.2) to its top and bottom.
  // Exact points: the quadric holds the cylinder, so the projections land on it to rounding; the
  // APSS sphere over the same support cannot (one curvature). With noise 0.002 in the positions
  // and 0.02 in the normals (about the particles'), measured 4.3e-4 off (a fifth of the noise),
  // the sphere 0.040.
  const double support = 0.8;
  bool all = false;
  double residualExact = 0.0;
  double residualNoisy = 0.0;
  const OrientedPoints exact = TubeSeenFromTwoSides(0.0, 61);
  const double worstExact = WorstOffTheTube(exact, support, all, residualExact);
  EXPECT_TRUE(all);
  const OrientedPoints noisy = TubeSeenFromTwoSides(0.002, 61);
  const double worstNoisy = WorstOffTheTube(noisy, support, all, residualNoisy);
  EXPECT_TRUE(all);
  double worstSphere = 0.0;
  for (int k = 0; k < 40; ++k)
  {
    const double x[3] = { 0.0, k % 2 ? -0.25 : 0.25, 0.01 * k - 0.2 };
    double z[3];
    ASSERT_TRUE(pcc::APSSProject(x, noisy.Normals.data(), AllPoints(noisy), support, 5, 0.0, z));
    worstSphere = std::max(worstSphere, std::abs(std::hypot(z[1], z[2]) - 0.25));
  }
  std::cout << "tube's missed bands: largest distance off, exact " << worstExact << ", noisy "
            << worstNoisy << ", sphere " << worstSphere << "; fit residual, exact " << residualExact
            << ", noisy " << residualNoisy << "\n";
  EXPECT_LT(worstExact, 1e-9);
  // The residual is the points' RMS distance from the quadric: 0 on exact points (to the
  // square root of the rounding of c^T V c: 1.9e-8 measured), about the noise (0.002) on noisy
  // ones.
  EXPECT_LT(residualExact, 1e-6);
  EXPECT_GT(residualNoisy, 0.5 * 0.002);
  EXPECT_LT(residualNoisy, 2.0 * 0.002);
  EXPECT_LT(worstNoisy, 0.002);
  EXPECT_GT(worstSphere, 5.0 * worstNoisy);
}

TEST(AlgebraicQuadric, SphereExactPlaneAndDegenerateRefused)
{
  // An exact sphere cap far from the origin: the projection is the radial one.
  const double center[3] = { 3e3, -1e3, 2e2 };
  const double axis[3] = { 0.0, 0.6, 0.8 };
  const OrientedPoints cap = SphereCap(center, 0.5, axis, 50.0 * Pi / 180.0, 500, 1.0, 67);
  const double x[3] = { center[0] + 0.05, center[1] + 0.35, center[2] + 0.45 };
  const pcc::AlgebraicQuadricResult fit =
    pcc::AlgebraicQuadricFit(x, All(cap), cap.Normals.data(), 1.0);
  ASSERT_TRUE(fit.Valid);
  double y[3];
  double normal[3];
  ASSERT_TRUE(fit.Project(x, y, normal));
  EXPECT_NEAR(Distance(y, center), 0.5, 1e-9);
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(normal[c], (y[c] - center[c]) / 0.5, 1e-7);
  }
  // A plane leaves the quadratic term across it free, a line more; too few points, or none
  // within the support: no fit, and Project leaves its outputs alone.
  OrientedPoints plane;
  OrientedPoints line;
  OrientedPoints few;
  const double up[3] = { 0.0, 0.0, 1.0 };
  for (int i = -5; i <= 5; ++i)
  {
    for (int j = -5; j <= 5; ++j)
    {
      const double p[3] = { 0.1 * i, 0.1 * j, 0.0 };
      plane.Add(p, up);
      if (j == 0)
      {
        line.Add(p, up);
      }
      if (j == 0 && i < 0)
      {
        few.Add(p, up);
      }
    }
  }
  const double q[3] = { 0.05, 0.02, 0.1 };
  for (const OrientedPoints* cloud : { &plane, &line, &few })
  {
    const pcc::AlgebraicQuadricResult none =
      pcc::AlgebraicQuadricFit(q, All(*cloud), cloud->Normals.data(), 2.0);
    EXPECT_FALSE(none.Valid);
    double untouched[3] = { -1.0, -1.0, -1.0 };
    EXPECT_FALSE(none.Project(q, untouched, normal));
    EXPECT_EQ(untouched[0], -1.0);
  }
  EXPECT_FALSE(pcc::AlgebraicQuadricFit(q, All(plane), plane.Normals.data(), 1e-3).Valid);
}
