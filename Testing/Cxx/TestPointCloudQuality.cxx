// vtkPointCloudQuality: every figure against geometry whose answer is known in closed form (a
// faceted unit sphere, a plane), plus the outputs' layout, determinism and bad inputs.
#include "TestHelpers.h"
#include "vtkPointCloudQuality.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointCloudUtilities.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTriangle.h"
#include "vtkUnstructuredGrid.h"

#include "Kernels/Random.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

using pcc::testing::ErrorCounter;

namespace
{

const double Nan = std::numeric_limits<double>::quiet_NaN();

// The reference of most tests: a unit UV sphere laid out like vtkSphereSource's (two poles,
// 199 rings of 200 vertices, 79600 triangles), built here so the test needs no more VTK modules
// than the filter. Its vertices lie on the sphere and its triangles inside it.
vtkSmartPointer<vtkPolyData> MakeSphere(int theta = 200, int phi = 200)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->InsertNextPoint(0.0, 0.0, 1.0);
  for (int k = 1; k < phi; ++k)
  {
    const double p = vtkMath::Pi() * k / phi;
    for (int j = 0; j < theta; ++j)
    {
      const double t = 2.0 * vtkMath::Pi() * j / theta;
      points->InsertNextPoint(std::sin(p) * std::cos(t), std::sin(p) * std::sin(t), std::cos(p));
    }
  }
  const vtkIdType south = points->InsertNextPoint(0.0, 0.0, -1.0);
  auto ring = [theta](int k, int j) { return 1 + (k - 1) * theta + (j % theta); };
  vtkNew<vtkCellArray> triangles;
  for (int j = 0; j < theta; ++j)
  {
    const vtkIdType top[3] = { 0, ring(1, j), ring(1, j + 1) };
    triangles->InsertNextCell(3, top);
    const vtkIdType bottom[3] = { south, ring(phi - 1, j + 1), ring(phi - 1, j) };
    triangles->InsertNextCell(3, bottom);
    for (int k = 1; k + 1 < phi; ++k)
    {
      const vtkIdType first[3] = { ring(k, j), ring(k + 1, j), ring(k + 1, j + 1) };
      const vtkIdType second[3] = { ring(k, j), ring(k + 1, j + 1), ring(k, j + 1) };
      triangles->InsertNextCell(3, first);
      triangles->InsertNextCell(3, second);
    }
  }
  auto sphere = vtkSmartPointer<vtkPolyData>::New();
  sphere->SetPoints(points);
  sphere->SetPolys(triangles);
  return sphere;
}

// Largest gap between the unit sphere and its facets: a triangle with vertices on the sphere and
// circumradius rho lies in a plane at distance sqrt(1 - rho^2) from the centre, so no point of it
// is closer to the centre than that, and 1 - sqrt(1 - rho^2) bounds its gap to the sphere.
double FacetingGap(vtkPolyData* mesh)
{
  double gap = 0.0;
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType npts;
  const vtkIdType* pts;
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
  {
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      mesh->GetPoint(pts[k], p[k]);
    }
    const double a = std::sqrt(vtkMath::Distance2BetweenPoints(p[1], p[2]));
    const double b = std::sqrt(vtkMath::Distance2BetweenPoints(p[0], p[2]));
    const double c = std::sqrt(vtkMath::Distance2BetweenPoints(p[0], p[1]));
    double u[3], v[3], n[3];
    vtkMath::Subtract(p[1], p[0], u);
    vtkMath::Subtract(p[2], p[0], v);
    vtkMath::Cross(u, v, n);
    const double area = 0.5 * vtkMath::Norm(n);
    const double rho = a * b * c / (4.0 * area);
    gap = std::max(gap, 1.0 - std::sqrt(std::max(0.0, 1.0 - rho * rho)));
  }
  return gap;
}

vtkSmartPointer<vtkPolyData> MakeCloud(const std::vector<std::array<double, 3>>& xyz)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(xyz.size()));
  for (std::size_t i = 0; i < xyz.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), xyz[i].data());
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  vtkPointCloudUtilities::GenerateVertexCells(cloud);
  return cloud;
}

// `count` uniform directions (normalised Gaussian triples) scaled to `radius`, keeping only those
// that `keep` accepts (all when it is empty).
std::vector<std::array<double, 3>> SpherePoints(vtkIdType count, std::uint64_t seed, double radius,
  const std::function<bool(const double*)>& keep = {})
{
  std::vector<std::array<double, 3>> xyz;
  for (vtkIdType i = 0; i < count; ++i)
  {
    pcc::CounterRandom rng(seed, 0, static_cast<std::uint64_t>(i));
    double d[3] = { rng.Gaussian(), rng.Gaussian(), rng.Gaussian() };
    vtkMath::Normalize(d);
    if (!keep || keep(d))
    {
      xyz.push_back({ radius * d[0], radius * d[1], radius * d[2] });
    }
  }
  return xyz;
}

vtkSmartPointer<vtkPointCloudQuality> Measure(
  vtkDataObject* points, vtkDataObject* reference, vtkDataObject* raw = nullptr)
{
  auto quality = vtkSmartPointer<vtkPointCloudQuality>::New();
  quality->SetInputData(0, points);
  quality->SetReferenceData(reference);
  if (raw)
  {
    quality->SetRawInputData(raw);
  }
  quality->Update();
  return quality;
}

// The largest difference between the filter's DistanceToSurface of the points xyz and the
// minimum over every triangle of the mesh of vtkTriangle's own point-triangle distance.
double WorstDistanceError(const std::vector<std::array<double, 3>>& xyz, vtkPolyData* mesh)
{
  auto q = Measure(MakeCloud(xyz), mesh);
  auto distances =
    vtkDoubleArray::SafeDownCast(q->GetOutput()->GetPointData()->GetArray("DistanceToSurface"));
  if (!distances || distances->GetNumberOfTuples() != static_cast<vtkIdType>(xyz.size()))
  {
    return std::numeric_limits<double>::infinity();
  }
  vtkNew<vtkTriangle> triangle;
  vtkNew<vtkIdList> ids;
  double worst = 0.0;
  for (std::size_t i = 0; i < xyz.size(); ++i)
  {
    double best = VTK_DOUBLE_MAX;
    for (vtkIdType t = 0; t < mesh->GetNumberOfPolys(); ++t)
    {
      mesh->GetPolys()->GetCellAtId(t, ids);
      for (int k = 0; k < 3; ++k)
      {
        triangle->GetPoints()->SetPoint(k, mesh->GetPoint(ids->GetId(k)));
      }
      double closest[3], pcoords[3], dist2, weights[3];
      int subId;
      triangle->EvaluatePosition(xyz[i].data(), closest, subId, pcoords, dist2, weights);
      best = std::min(best, dist2);
    }
    worst = std::max(worst, std::abs(distances->GetValue(i) - std::sqrt(best)));
  }
  return worst;
}

const char* const FigureNames[] = { "Points", "AccuracyMean", "AccuracyMedian", "AccuracyP95",
  "AccuracyMax", "OutlierResidue", "Completeness005", "Completeness01", "Completeness02",
  "HoleFill", "HoleSamples", "UniformityCV", "UniformityP95OverMedian", "Chamfer", "BorderGrowth",
  "Pieces", "ReferencePieces", "Diagonal" };

std::vector<double> Getters(vtkPointCloudQuality* q)
{
  return { static_cast<double>(q->GetNumberOfPoints()), q->GetAccuracyMean(),
    q->GetAccuracyMedian(), q->GetAccuracyP95(), q->GetAccuracyMax(), q->GetOutlierResidue(),
    q->GetCompleteness(0), q->GetCompleteness(1), q->GetCompleteness(2), q->GetHoleFill(),
    static_cast<double>(q->GetNumberOfHoleSamples()), q->GetUniformityCV(),
    q->GetUniformityP95OverMedian(), q->GetChamfer(), q->GetBorderGrowth(),
    static_cast<double>(q->GetNumberOfPieces()),
    static_cast<double>(q->GetNumberOfReferencePieces()), q->GetDiagonal() };
}

bool SameOrBothNan(double a, double b)
{
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

const double SphereDiagonal = 2.0 * std::sqrt(3.0);

TEST(PointCloudQuality, PointsOnTheSurfaceHaveZeroDistance)
{
  auto sphere = MakeSphere();
  // The mesh's own vertices (its triangles come along: the output keeps them).
  auto onVertices = Measure(sphere, sphere);
  EXPECT_NEAR(onVertices->GetDiagonal(), SphereDiagonal, 1e-12);
  EXPECT_LT(onVertices->GetAccuracyMax(), 1e-9);
  EXPECT_EQ(onVertices->GetOutlierResidue(), 0.0);
  EXPECT_EQ(onVertices->GetOutput()->GetNumberOfPolys(), sphere->GetNumberOfPolys());

  // Random barycentric points inside random triangles.
  std::vector<std::array<double, 3>> xyz;
  vtkCellArray* polys = sphere->GetPolys();
  const vtkIdType triangles = polys->GetNumberOfCells();
  vtkNew<vtkIdList> ids;
  for (int i = 0; i < 20000; ++i)
  {
    pcc::CounterRandom rng(7, 0, i);
    polys->GetCellAtId(static_cast<vtkIdType>(rng.Below(triangles)), ids);
    const double s = std::sqrt(rng.Uniform()), r = rng.Uniform();
    const double w[3] = { 1.0 - s, s * (1.0 - r), s * r };
    std::array<double, 3> x = { 0.0, 0.0, 0.0 };
    for (int k = 0; k < 3; ++k)
    {
      double p[3];
      sphere->GetPoint(ids->GetId(k), p);
      for (int c = 0; c < 3; ++c)
      {
        x[c] += w[k] * p[c];
      }
    }
    xyz.push_back(x);
  }
  auto onTriangles = Measure(MakeCloud(xyz), sphere);
  EXPECT_EQ(onTriangles->GetNumberOfPoints(), 20000);
  EXPECT_LT(onTriangles->GetAccuracyMax(), 1e-9);
  EXPECT_LT(onTriangles->GetAccuracyMean(), 1e-9);
  EXPECT_EQ(onTriangles->GetOutlierResidue(), 0.0);
  auto distances = vtkDoubleArray::SafeDownCast(
    onTriangles->GetOutput()->GetPointData()->GetArray("DistanceToSurface"));
  ASSERT_NE(distances, nullptr);
  EXPECT_EQ(distances->GetNumberOfTuples(), 20000);
  EXPECT_LT(distances->GetRange()[1], 1e-9 * SphereDiagonal);
}

TEST(PointCloudQuality, DistancesMatchBruteForce)
{
  // A coarse sphere (3120 triangles) and points inside, outside and far from it: the located
  // distance must be the minimum over every triangle.
  auto sphere = MakeSphere(40, 40);
  std::vector<std::array<double, 3>> xyz;
  for (int i = 0; i < 500; ++i)
  {
    pcc::CounterRandom rng(91, 0, i);
    double u[3] = { rng.Gaussian(), rng.Gaussian(), rng.Gaussian() };
    vtkMath::Normalize(u);
    const double radius = rng.Uniform(0.3, 2.5);
    xyz.push_back({ radius * u[0], radius * u[1], radius * u[2] });
  }
  EXPECT_LT(WorstDistanceError(xyz, sphere), 1e-12);
}

TEST(PointCloudQuality, TrianglesOfMixedSizes)
{
  // A fine grid with jittered corners (800 triangles, many obtuse, edges up to about 0.01, so the
  // nearest corner of a point is often no corner of its closest triangle) on a coarse one (200
  // triangles, edges up to 0.28, dozens of times the median: all "large"), and one triangle some 40
  // long slanting across the space above them, whose closest points to the queries lie tens of
  // units from its corners.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> triangles;
  auto grid = [&](double origin, double size, int cells, double z, double jitter)
  {
    const vtkIdType first = points->GetNumberOfPoints();
    for (int j = 0; j <= cells; ++j)
    {
      for (int i = 0; i <= cells; ++i)
      {
        pcc::CounterRandom rng(92, static_cast<std::uint64_t>(first), j * (cells + 1) + i);
        const double dx = jitter * rng.Uniform(-1.0, 1.0), dy = jitter * rng.Uniform(-1.0, 1.0);
        points->InsertNextPoint(
          origin + size * (i + dx) / cells, origin + size * (j + dy) / cells, z);
      }
    }
    for (int j = 0; j < cells; ++j)
    {
      for (int i = 0; i < cells; ++i)
      {
        const vtkIdType a = first + j * (cells + 1) + i;
        const vtkIdType lower[3] = { a, a + 1, a + cells + 2 };
        const vtkIdType upper[3] = { a, a + cells + 2, a + cells + 1 };
        triangles->InsertNextCell(3, lower);
        triangles->InsertNextCell(3, upper);
      }
    }
  };
  grid(0.0, 0.1, 20, 0.0, 0.3);
  grid(-1.0, 2.0, 10, -0.02, 0.0);
  const vtkIdType huge[3] = { points->InsertNextPoint(-20.0, -20.0, -1.0),
    points->InsertNextPoint(20.0, -20.0, 3.0), points->InsertNextPoint(0.0, 25.0, 1.5) };
  triangles->InsertNextCell(3, huge);
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(triangles);

  // Half the points close to the fine grid (within a few of its edges), half anywhere over the
  // coarse one, up to above the huge triangle (about 1.3 over the grids).
  std::vector<std::array<double, 3>> xyz;
  for (int i = 0; i < 600; ++i)
  {
    pcc::CounterRandom rng(93, 0, i);
    if (i % 2)
    {
      xyz.push_back(
        { rng.Uniform(-0.01, 0.11), rng.Uniform(-0.01, 0.11), rng.Uniform(-0.01, 0.03) });
    }
    else
    {
      xyz.push_back({ rng.Uniform(-1.5, 1.5), rng.Uniform(-1.5, 1.5), rng.Uniform(-0.5, 2.5) });
    }
  }
  EXPECT_LT(WorstDistanceError(xyz, mesh), 1e-12);
}

TEST(PointCloudQuality, UnusedPointsAreNoSurface)
{
  // The unit square as 2 triangles, with a point that no triangle uses at (5, 5, 5) and another
  // that only a vertex cell uses at (0.5, 0.5, 0.2): neither is surface, though each is the
  // nearest point of the reference to one of the measured points.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(5, 5, 5);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(1, 1, 0);
  points->InsertNextPoint(0.5, 0.5, 0.2);
  points->InsertNextPoint(0, 1, 0);
  const vtkIdType first[3] = { 0, 2, 3 }, second[3] = { 0, 3, 5 }, vertex[1] = { 4 };
  vtkNew<vtkCellArray> triangles, verts;
  triangles->InsertNextCell(3, first);
  triangles->InsertNextCell(3, second);
  verts->InsertNextCell(1, vertex);
  vtkNew<vtkPolyData> square;
  square->SetPoints(points);
  square->SetPolys(triangles);
  square->SetVerts(verts);
  auto q = Measure(MakeCloud({ { 5.0, 5.0, 5.1 }, { 0.5, 0.5, 0.25 } }), square);
  auto distances =
    vtkDoubleArray::SafeDownCast(q->GetOutput()->GetPointData()->GetArray("DistanceToSurface"));
  ASSERT_NE(distances, nullptr);
  // (5, 5, 5.1) is nearest the corner (1, 1, 0).
  EXPECT_NEAR(distances->GetValue(0), std::sqrt(16.0 + 16.0 + 5.1 * 5.1), 1e-12);
  EXPECT_NEAR(distances->GetValue(1), 0.25, 1e-12);
}

TEST(PointCloudQuality, PolygonsAndStripsAreTriangulated)
{
  // The unit square as one quad, and as one triangle strip; a vertex and a line ride along and
  // must not count as surface.
  vtkNew<vtkPoints> corners;
  corners->SetDataTypeToDouble();
  corners->InsertNextPoint(0, 0, 0);
  corners->InsertNextPoint(1, 0, 0);
  corners->InsertNextPoint(1, 1, 0);
  corners->InsertNextPoint(0, 1, 0);
  corners->InsertNextPoint(0.5, 0.5, 0.8);
  const vtkIdType quad[4] = { 0, 1, 2, 3 }, strip[4] = { 0, 1, 3, 2 }, line[2] = { 0, 4 },
                  vertex[1] = { 4 };
  vtkNew<vtkCellArray> polys, strips, lines, verts;
  polys->InsertNextCell(4, quad);
  strips->InsertNextCell(4, strip);
  lines->InsertNextCell(2, line);
  verts->InsertNextCell(1, vertex);
  vtkNew<vtkPolyData> asQuad, asStrip;
  for (vtkPolyData* square : { asQuad.GetPointer(), asStrip.GetPointer() })
  {
    square->SetPoints(corners);
    square->SetLines(lines);
    square->SetVerts(verts);
  }
  asQuad->SetPolys(polys);
  asStrip->SetStrips(strips);
  // (0.5, 0.5, 0.5) is 0.5 above the square (0.3 from the lifted vertex); (2, 0.5, 0) is 1 past
  // its edge.
  auto cloud = MakeCloud({ { 0.5, 0.5, 0.5 }, { 2.0, 0.5, 0.0 } });
  for (vtkPolyData* reference : { asQuad.GetPointer(), asStrip.GetPointer() })
  {
    auto q = Measure(cloud, reference);
    const double D = std::sqrt(2.0); // of the square: the lifted vertex is no surface
    EXPECT_NEAR(q->GetDiagonal(), D, 1e-12);
    EXPECT_NEAR(q->GetAccuracyMax(), 1.0 / D, 1e-12);
    EXPECT_NEAR(q->GetAccuracyMean(), 0.75 / D, 1e-12);
  }
}

TEST(PointCloudQuality, PushedOutSphere)
{
  auto sphere = MakeSphere();
  const double D = SphereDiagonal;
  const double gap = FacetingGap(sphere);
  // The facets stay within 2e-4 of the sphere: small next to every offset below.
  ASSERT_LT(gap, 2e-4);

  // Pushed out by d = 0.01 D: every point is at least d from the (inscribed) mesh and at most
  // d + gap (the mesh point straight below it).
  const double d = 0.01 * D;
  const int n = 20000;
  auto cloud = MakeCloud(SpherePoints(n, 11, 1.0 + d));
  auto q = Measure(cloud, sphere);
  const double lo = d / D - 1e-12, hi = (d + gap) / D + 1e-12;
  for (double figure :
    { q->GetAccuracyMean(), q->GetAccuracyMedian(), q->GetAccuracyP95(), q->GetAccuracyMax() })
  {
    EXPECT_GE(figure, lo);
    EXPECT_LE(figure, hi);
  }
  auto distances =
    vtkDoubleArray::SafeDownCast(q->GetOutput()->GetPointData()->GetArray("DistanceToSurface"));
  ASSERT_NE(distances, nullptr);
  EXPECT_GE(distances->GetRange()[0], d - 1e-12);
  EXPECT_LE(distances->GetRange()[1], d + gap + 1e-12);

  // Chamfer = (A + B) / 2D. A, the mean point-to-surface distance, is in [d, d + gap]. B, the
  // mean sample-to-nearest-point distance, is sqrt(d^2 + t^2) averaged over t, the tangential
  // offset to the nearest of n uniform points at radius 1 + d: P(t > s) = exp(-c s^2) with
  // c = n / (4 (1 + d)), so B = d + (1/2) sqrt(pi / c) exp(c d^2) erfc(d sqrt(c)) (about
  // d + 1 / (2 c d)), give or take the gap. The sampling noise is near 3e-6.
  const double c = n / (4.0 * (1.0 + d));
  const double x = d * std::sqrt(c);
  const double b = d + 0.5 * std::sqrt(vtkMath::Pi() / c) * std::exp(x * x) * std::erfc(x);
  EXPECT_GE(q->GetChamfer(), 0.5 * (d + b) / D - 1e-5);
  EXPECT_LE(q->GetChamfer(), 0.5 * (d + b + 2.0 * gap) / D + 1e-5);
  std::cout << "pushed by 0.01 D: accuracy mean " << q->GetAccuracyMean() << " max "
            << q->GetAccuracyMax() << ", Chamfer " << q->GetChamfer() << " (model "
            << 0.5 * (d + b) / D << " + [0, " << gap / D << "])\n";

  // Outlier residue on either side of OutlierDistance = 0.01 D, and completeness likewise: the
  // samples are at least the offset away from every point.
  auto far = Measure(MakeCloud(SpherePoints(5000, 12, 1.0 + 0.02 * D)), sphere);
  EXPECT_EQ(far->GetOutlierResidue(), 1.0);
  EXPECT_EQ(far->GetCompleteness(0), 0.0);
  EXPECT_EQ(far->GetCompleteness(1), 0.0);
  auto near = Measure(MakeCloud(SpherePoints(20000, 13, 1.0 + 0.005 * D)), sphere);
  EXPECT_EQ(near->GetOutlierResidue(), 0.0);
  EXPECT_EQ(near->GetCompleteness(2), 1.0);
  EXPECT_LT(near->GetCompleteness(0), 1e-3);
}

TEST(PointCloudQuality, HemisphereIsHalfComplete)
{
  auto sphere = MakeSphere();
  const double D = SphereDiagonal;
  auto upper = SpherePoints(40000, 21, 1.0, [](const double* x) { return x[2] >= 0.0; });
  // Points per unit area on the upper half.
  const double lambda = static_cast<double>(upper.size()) / (2.0 * vtkMath::Pi());
  auto q = Measure(MakeCloud(upper), sphere);
  for (int i = 0; i < vtkPointCloudQuality::NumberOfCompletenessRadii; ++i)
  {
    // Half the samples lie on the covered half; one of them is missed only when its r-disc holds
    // no point (Poisson void probability exp(-lambda pi r^2)). Below the rim, a sample at depth
    // delta (area fraction d delta / 2) is reached when a point falls in the part of its r-disc
    // beyond the rim, a circular segment of area A = r^2 acos(delta / r) - delta
    // sqrt(r^2 - delta^2). Planar approximations: r <= 0.07 on a unit sphere.
    const double r = vtkPointCloudQuality::GetCompletenessRadius(i) * D;
    double band = 0.0;
    const int steps = 2000;
    for (int k = 0; k < steps; ++k)
    {
      const double delta = (k + 0.5) / steps * r;
      const double segment =
        r * r * std::acos(delta / r) - delta * std::sqrt(r * r - delta * delta);
      band += (1.0 - std::exp(-lambda * segment)) * r / steps;
    }
    const double expected = 0.5 * (1.0 - std::exp(-lambda * vtkMath::Pi() * r * r)) + 0.5 * band;
    // 100000 samples: binomial sigma 0.0016.
    EXPECT_NEAR(q->GetCompleteness(i), expected, 0.005) << "radius " << r / D;
    EXPECT_NEAR(q->GetCompleteness(i), 0.5, 0.04);
    std::cout << "hemisphere completeness at " << r / D << " D: " << q->GetCompleteness(i)
              << " (expected " << expected << ")\n";
  }
  EXPECT_EQ(q->GetNumberOfHoleSamples(), 0); // no raw input: no hole figures
  EXPECT_TRUE(std::isnan(q->GetHoleFill()));
}

TEST(PointCloudQuality, HoleFill)
{
  auto sphere = MakeSphere();
  const double D = SphereDiagonal;
  const double capAngle = vtkMath::RadiansFromDegrees(30.0);
  const double cosCap = std::cos(capAngle);
  auto raw =
    MakeCloud(SpherePoints(50000, 31, 1.0, [cosCap](const double* x) { return x[2] < cosCap; }));
  auto full = MakeCloud(SpherePoints(50000, 32, 1.0));

  auto filled = Measure(full, sphere, raw);
  const vtkIdType samples = filled->GetNumberOfSurfaceSamples();
  // A sample in the cap at depth delta below its rim is a hole sample when no raw point lies in
  // the part of its h-disc beyond the rim (h = 0.01 D): certain for delta >= h, i.e. inside the
  // cap shrunk by the angle 2 asin(h / 2), and with probability exp(-lambda A(delta)) in the
  // band of depth < h (A the circular segment, lambda the raw points per unit area; band area
  // fraction sin(cap) / 2 per unit depth).
  const double h = filled->GetHoleDistance() * D;
  const double lambda = 50000 / (4.0 * vtkMath::Pi());
  double band = 0.0;
  const int steps = 2000;
  for (int k = 0; k < steps; ++k)
  {
    const double delta = (k + 0.5) / steps * h;
    const double segment = h * h * std::acos(delta / h) - delta * std::sqrt(h * h - delta * delta);
    band += std::exp(-lambda * segment) * h / steps;
  }
  const double inner = capAngle - 2.0 * std::asin(h / 2.0);
  const double expectedHoles =
    samples * (0.5 * (1.0 - std::cos(inner)) + 0.5 * std::sin(capAngle) * band);
  // Binomial noise is 1.3 % of the count.
  EXPECT_NEAR(filled->GetNumberOfHoleSamples(), expectedHoles, 0.04 * expectedHoles);
  EXPECT_GT(filled->GetHoleFill(), 0.99);
  std::cout << "hole samples " << filled->GetNumberOfHoleSamples() << " (expected " << expectedHoles
            << ", whole cap " << samples * 0.5 * (1.0 - cosCap) << "), hole fill "
            << filled->GetHoleFill() << "\n";

  // The raw scan measured against itself fills nothing, by definition.
  auto unfilled = Measure(raw, sphere, raw);
  EXPECT_EQ(unfilled->GetNumberOfHoleSamples(), filled->GetNumberOfHoleSamples());
  EXPECT_EQ(unfilled->GetHoleFill(), 0.0);
}

TEST(PointCloudQuality, Uniformity)
{
  // A unit square of 10 x 10 quads: the filter has to triangulate it.
  vtkNew<vtkPolyData> plane;
  {
    vtkNew<vtkPoints> corners;
    for (int j = 0; j <= 10; ++j)
    {
      for (int i = 0; i <= 10; ++i)
      {
        corners->InsertNextPoint(i / 10.0, j / 10.0, 0.0);
      }
    }
    vtkNew<vtkCellArray> quads;
    for (int j = 0; j < 10; ++j)
    {
      for (int i = 0; i < 10; ++i)
      {
        const vtkIdType a = j * 11 + i;
        const vtkIdType quad[4] = { a, a + 1, a + 12, a + 11 };
        quads->InsertNextCell(4, quad);
      }
    }
    plane->SetPoints(corners);
    plane->SetPolys(quads);
  }

  std::vector<std::array<double, 3>> grid;
  for (int i = 0; i <= 100; ++i)
  {
    for (int j = 0; j <= 100; ++j)
    {
      grid.push_back({ i / 100.0, j / 100.0, 0.0 });
    }
  }
  auto regular = Measure(MakeCloud(grid), plane.GetPointer());
  EXPECT_LT(regular->GetUniformityCV(), 1e-9);
  EXPECT_NEAR(regular->GetUniformityP95OverMedian(), 1.0, 1e-9);
  EXPECT_LT(regular->GetAccuracyMax(), 1e-12);
  EXPECT_NEAR(regular->GetDiagonal(), std::sqrt(2.0), 1e-12);

  // A Poisson process in the plane: the nearest-neighbour distance is Rayleigh distributed, with
  // CV = sqrt((4 - pi) / pi) = 0.523 and P95 / median = sqrt(ln 20 / ln 2) = 2.079; the square's
  // edges lengthen a few distances.
  std::vector<std::array<double, 3>> random;
  for (int i = 0; i < 20000; ++i)
  {
    pcc::CounterRandom rng(41, 0, i);
    random.push_back({ rng.Uniform(), rng.Uniform(), 0.0 });
  }
  auto poisson = Measure(MakeCloud(random), plane.GetPointer());
  EXPECT_NEAR(poisson->GetUniformityCV(), std::sqrt((4.0 - vtkMath::Pi()) / vtkMath::Pi()), 0.04);
  EXPECT_NEAR(
    poisson->GetUniformityP95OverMedian(), std::sqrt(std::log(20.0) / std::log(2.0)), 0.1);
  std::cout << "random points in a square: CV " << poisson->GetUniformityCV() << " P95/median "
            << poisson->GetUniformityP95OverMedian() << "\n";

  // Coincident points have spacing 0 and count: spacings 0, 0, 1 -> mean 1/3, population std
  // sqrt(2) / 3, CV sqrt(2); the median is 0, so P95 / median is undefined.
  auto duplicates =
    Measure(MakeCloud({ { 0.5, 0.5, 0 }, { 0.5, 0.5, 0 }, { 0.5, 0.6, 0 } }), plane.GetPointer());
  EXPECT_NEAR(duplicates->GetUniformityCV(), std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(std::isnan(duplicates->GetUniformityP95OverMedian()));

  // One point: no neighbour, so no uniformity, but no error either.
  auto single = vtkSmartPointer<vtkPointCloudQuality>::New();
  ErrorCounter errors(single);
  single->SetInputData(MakeCloud({ { 0.5, 0.5, 0.25 } }));
  single->SetReferenceData(plane.GetPointer());
  single->Update();
  EXPECT_EQ(errors.Count, 0);
  EXPECT_EQ(single->GetNumberOfPoints(), 1);
  EXPECT_NEAR(single->GetAccuracyMean(), 0.25 / std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(std::isnan(single->GetUniformityCV()));
  EXPECT_TRUE(std::isnan(single->GetUniformityP95OverMedian()));
}

TEST(PointCloudQuality, TableAndFieldDataEqualTheGetters)
{
  auto sphere = MakeSphere();
  auto raw = MakeCloud(SpherePoints(20000, 51, 1.0, [](const double* x) { return x[2] < 0.8; }));
  auto cloud = MakeCloud(SpherePoints(30000, 52, 1.01));
  vtkNew<vtkDoubleArray> userArray;
  userArray->SetName("UserFigure");
  userArray->InsertNextValue(3.0);
  cloud->GetFieldData()->AddArray(userArray);

  auto q = Measure(cloud, sphere, raw);
  const std::vector<double> getters = Getters(q);
  vtkTable* table = q->GetFiguresOutput();
  ASSERT_NE(table, nullptr);
  ASSERT_EQ(table->GetNumberOfRows(), 18);
  auto names = vtkStringArray::SafeDownCast(table->GetColumnByName("Figure"));
  auto values = vtkDoubleArray::SafeDownCast(table->GetColumnByName("Value"));
  ASSERT_NE(names, nullptr);
  ASSERT_NE(values, nullptr);
  vtkFieldData* fd = q->GetOutput()->GetFieldData();
  for (int i = 0; i < 18; ++i)
  {
    EXPECT_EQ(names->GetValue(i), FigureNames[i]);
    EXPECT_TRUE(SameOrBothNan(values->GetValue(i), getters[i])) << FigureNames[i];
    auto array = vtkDoubleArray::SafeDownCast(fd->GetAbstractArray(FigureNames[i]));
    ASSERT_NE(array, nullptr) << FigureNames[i];
    ASSERT_EQ(array->GetNumberOfTuples(), 1);
    EXPECT_TRUE(SameOrBothNan(array->GetValue(0), getters[i])) << FigureNames[i];
  }
  // Every figure is defined here, but the border growth of a closed reference.
  for (std::size_t i = 0; i < getters.size(); ++i)
  {
    EXPECT_EQ(std::isnan(getters[i]), std::string(FigureNames[i]) == "BorderGrowth")
      << FigureNames[i];
  }
  EXPECT_EQ(q->GetNumberOfPieces(), 1);
  EXPECT_EQ(q->GetNumberOfReferencePieces(), 1);
  // The input's own field data passes through, and the input itself is left untouched.
  EXPECT_NE(fd->GetAbstractArray("UserFigure"), nullptr);
  EXPECT_EQ(cloud->GetFieldData()->GetAbstractArray("AccuracyMean"), nullptr);
  EXPECT_EQ(cloud->GetPointData()->GetArray("DistanceToSurface"), nullptr);
  EXPECT_EQ(q->GetOutput()->GetNumberOfVerts(), 30000);
}

TEST(PointCloudQuality, AnyPointSetBecomesAVertexCloud)
{
  auto sphere = MakeSphere();
  auto cloud = MakeCloud(SpherePoints(1000, 61, 1.0));
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(cloud->GetPoints());
  auto q = Measure(grid, sphere);
  EXPECT_EQ(q->GetOutput()->GetNumberOfPoints(), 1000);
  EXPECT_EQ(q->GetOutput()->GetNumberOfVerts(), 1000);
  EXPECT_EQ(q->GetNumberOfPoints(), 1000);
}

TEST(PointCloudQuality, SameFiguresAtAnyThreadCount)
{
  auto sphere = MakeSphere();
  auto raw = MakeCloud(SpherePoints(20000, 71, 1.0, [](const double* x) { return x[0] < 0.7; }));
  auto cloud = MakeCloud(SpherePoints(20000, 72, 1.003));
  auto run = [&](int threads, int seed)
  {
    auto q = vtkSmartPointer<vtkPointCloudQuality>::New();
    q->SetInputData(cloud);
    q->SetReferenceData(sphere);
    q->SetRawInputData(raw);
    q->SetNumberOfSurfaceSamples(20000);
    q->SetRandomSeed(seed);
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ threads }, [&]() { q->Update(); });
    return q;
  };
  auto q1 = run(1, 1), q3 = run(3, 1);
  const std::vector<double> one = Getters(q1), three = Getters(q3);
  for (std::size_t i = 0; i < one.size(); ++i)
  {
    EXPECT_TRUE(SameOrBothNan(one[i], three[i])) << FigureNames[i];
  }
  auto d1 = q1->GetOutput()->GetPointData()->GetArray("DistanceToSurface");
  auto d3 = q3->GetOutput()->GetPointData()->GetArray("DistanceToSurface");
  for (vtkIdType i = 0; i < d1->GetNumberOfTuples(); ++i)
  {
    ASSERT_EQ(d1->GetTuple1(i), d3->GetTuple1(i)) << "point " << i;
  }
  // Another seed draws other samples: the sample-based figures move, the point-based ones not.
  auto reseeded = run(2, 2);
  EXPECT_EQ(reseeded->GetAccuracyMean(), q1->GetAccuracyMean());
  EXPECT_EQ(reseeded->GetUniformityCV(), q1->GetUniformityCV());
  EXPECT_NE(reseeded->GetChamfer(), q1->GetChamfer());
  EXPECT_NE(reseeded->GetNumberOfHoleSamples(), q1->GetNumberOfHoleSamples());
}

TEST(PointCloudQuality, BadInputsReportAnErrorAndGiveEmptyOutputs)
{
  auto sphere = MakeSphere();
  auto cloud = MakeCloud(SpherePoints(100, 81, 1.0));

  auto expectError = [](vtkPointCloudQuality* q, const char* what)
  {
    ErrorCounter errors(q);
    q->Update();
    EXPECT_GE(errors.Count, 1) << what;
    EXPECT_EQ(q->GetOutput()->GetNumberOfPoints(), 0) << what;
    EXPECT_EQ(q->GetFiguresOutput()->GetNumberOfRows(), 0) << what;
    EXPECT_EQ(q->GetNumberOfPoints(), 0) << what;
    EXPECT_TRUE(std::isnan(q->GetAccuracyMean())) << what;
    EXPECT_TRUE(std::isnan(q->GetCompleteness(0))) << what;
  };

  {
    vtkNew<vtkPointCloudQuality> q;
    q->SetInputData(cloud);
    expectError(q, "no reference");
  }
  {
    vtkNew<vtkPointCloudQuality> q;
    q->SetInputData(vtkNew<vtkPolyData>().GetPointer());
    q->SetReferenceData(sphere);
    expectError(q, "empty points");
  }
  {
    auto withNan = MakeCloud({ { 0, 0, 1 }, { Nan, 0, 0 }, { 1, 0, 0 } });
    vtkNew<vtkPointCloudQuality> q;
    q->SetInputData(withNan);
    q->SetReferenceData(sphere);
    expectError(q, "NaN point");
  }
  {
    // A reference of points and lines only: no surface to measure against.
    vtkNew<vtkPolyData> lines;
    lines->SetPoints(cloud->GetPoints());
    vtkNew<vtkCellArray> cells;
    const vtkIdType segment[2] = { 0, 1 };
    cells->InsertNextCell(2, segment);
    lines->SetLines(cells);
    vtkNew<vtkPointCloudQuality> q;
    q->SetInputData(cloud);
    q->SetReferenceData(lines);
    expectError(q, "reference without triangles");
  }
  {
    // An error after a good run must not leave the good run's output or figures behind.
    vtkNew<vtkPointCloudQuality> q;
    q->SetInputData(cloud);
    q->SetReferenceData(sphere);
    q->Update();
    ASSERT_EQ(q->GetNumberOfPoints(), 100);
    q->SetInputData(vtkNew<vtkPolyData>().GetPointer());
    expectError(q, "empty points after a good run");
  }
}

// The reference with its cells replaced by `cells` (as polygons or as strips).
vtkSmartPointer<vtkPolyData> WithCells(vtkPolyData* mesh, vtkCellArray* cells, bool strips)
{
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->SetPoints(mesh->GetPoints());
  if (strips)
  {
    result->SetStrips(cells);
  }
  else
  {
    result->SetPolys(cells);
  }
  return result;
}

TEST(PointCloudQuality, BadCellIdsReportAnErrorAndGiveEmptyOutputs)
{
  auto sphere = MakeSphere(40, 40);
  auto cloud = MakeCloud(SpherePoints(100, 82, 1.0));
  const vtkIdType n = sphere->GetNumberOfPoints();
  // A good triangle first, so that the bad cell is not the first one read.
  const std::vector<std::vector<vtkIdType>> badCells[] = {
    { { 0, 1, 2 }, { 0, 1, n } },           // triangle, id one past the end
    { { 0, 1, 2 }, { 0, -1, 2 } },          // triangle, negative id
    { { 0, 1, 2 }, { 0, 1, 2, 1000 * n } }, // quad, id far out of range
    { { 0, 1, 2 }, { 0, 1, -7, 3 } },       // quad, negative id
    { { 0, 1, 2 }, { 0, 1 } },              // polygon of two points
    { { 0, 1, 2 }, {} },                    // polygon of no point
  };
  for (const bool strips : { false, true })
  {
    for (const auto& cellList : badCells)
    {
      vtkNew<vtkCellArray> cells;
      for (const auto& cell : cellList)
      {
        cells->InsertNextCell(static_cast<vtkIdType>(cell.size()), cell.data());
      }
      auto reference = WithCells(sphere, cells, strips);
      vtkNew<vtkPointCloudQuality> q;
      ErrorCounter errors(q);
      q->SetInputData(cloud);
      q->SetReferenceData(reference);
      q->Update();
      const std::string what = std::string(strips ? "strip" : "polygon") + " of " +
        std::to_string(cellList.back().size()) + " ids";
      EXPECT_EQ(errors.Count, 1) << what;
      EXPECT_EQ(q->GetOutput()->GetNumberOfPoints(), 0) << what;
      EXPECT_EQ(q->GetFiguresOutput()->GetNumberOfRows(), 0) << what;
      EXPECT_TRUE(std::isnan(q->GetAccuracyMean())) << what;
    }
  }
}

TEST(PointCloudQuality, HugeCoordinatesAreRefused)
{
  auto sphere = MakeSphere(40, 40);
  auto cloud = MakeCloud(SpherePoints(100, 83, 1.0));

  // The sphere plus one triangle with a far corner: the triangle is "large" and goes through
  // the cell locator, whose vtkTriangle code aborts the process beyond about 1e150; at 1e200
  // the diagonal overflows to inf and every distance divided by it becomes 0.
  auto withFarTriangle = [&](double far)
  {
    auto mesh = vtkSmartPointer<vtkPolyData>::New();
    mesh->DeepCopy(sphere);
    const vtkIdType id = mesh->GetPoints()->InsertNextPoint(far, 0.0, 0.0);
    const vtkIdType triangle[3] = { 0, 1, id };
    mesh->GetPolys()->InsertNextCell(3, triangle);
    return mesh;
  };
  auto expectRefused =
    [](vtkDataObject* points, vtkDataObject* reference, vtkDataObject* raw, const char* what)
  {
    vtkNew<vtkPointCloudQuality> q;
    ErrorCounter errors(q);
    q->SetInputData(0, points);
    q->SetReferenceData(reference);
    if (raw)
    {
      q->SetRawInputData(raw);
    }
    q->Update();
    EXPECT_EQ(errors.Count, 1) << what;
    EXPECT_EQ(q->GetOutput()->GetNumberOfPoints(), 0) << what;
    EXPECT_TRUE(std::isnan(q->GetAccuracyMean())) << what;
    EXPECT_TRUE(std::isnan(q->GetDiagonal())) << what;
  };
  expectRefused(cloud, withFarTriangle(-2.4e163), nullptr, "reference corner at -2.4e163");
  expectRefused(cloud, withFarTriangle(-1e200), nullptr, "reference corner at -1e200");
  // A reference point that no triangle uses is checked all the same.
  {
    auto mesh = vtkSmartPointer<vtkPolyData>::New();
    mesh->DeepCopy(sphere);
    mesh->GetPoints()->InsertNextPoint(0.0, 0.0, 1e101);
    expectRefused(cloud, mesh, nullptr, "unused reference point at 1e101");
  }
  auto farCloud = MakeCloud({ { 0, 0, 1 }, { 0, 1, 0 }, { -1e200, 0, 0 } });
  expectRefused(farCloud, sphere, nullptr, "input point at -1e200");
  expectRefused(cloud, sphere, farCloud, "raw point at -1e200");

  // At the limit, 1e100, the reference is measured: the far triangle holds D, the sphere's
  // points are on the surface.
  auto q = Measure(cloud, withFarTriangle(1e100));
  EXPECT_EQ(q->GetNumberOfPoints(), 100);
  EXPECT_NEAR(q->GetDiagonal(), 1e100, 1e86);
  EXPECT_LT(q->GetAccuracyMax(), 1e-90);
}

TEST(PointCloudQuality, AbortLeavesEmptyOutputs)
{
  auto sphere = MakeSphere();
  auto q = vtkSmartPointer<vtkPointCloudQuality>::New();
  q->SetInputData(MakeCloud(SpherePoints(20000, 85, 1.0)));
  q->SetReferenceData(sphere);
  // Abort in the middle of the point-to-surface loop (progress 0.05 to 0.35); remember the
  // furthest progress reported short of the executive's final 1.
  double furthest = 0.0;
  vtkNew<vtkCallbackCommand> abort;
  abort->SetClientData(&furthest);
  abort->SetCallback(
    [](vtkObject* caller, unsigned long, void* furthestProgress, void*)
    {
      auto algorithm = static_cast<vtkAlgorithm*>(caller);
      double& seen = *static_cast<double*>(furthestProgress);
      if (algorithm->GetProgress() < 1.0)
      {
        seen = std::max(seen, algorithm->GetProgress());
      }
      if (algorithm->GetProgress() > 0.2)
      {
        algorithm->AbortExecuteOn();
      }
    });
  q->AddObserver(vtkCommand::ProgressEvent, abort);
  ErrorCounter errors(q);
  q->Update();
  EXPECT_EQ(errors.Count, 0);
  EXPECT_GT(furthest, 0.2);
  EXPECT_LT(furthest, 0.35); // stopped within the point loop
  EXPECT_EQ(q->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(q->GetFiguresOutput()->GetNumberOfRows(), 0);
  EXPECT_TRUE(std::isnan(q->GetAccuracyMean()));
}

TEST(PointCloudQuality, CompletenessRadiiAndClamps)
{
  EXPECT_EQ(vtkPointCloudQuality::GetCompletenessRadius(0), 0.005);
  EXPECT_EQ(vtkPointCloudQuality::GetCompletenessRadius(1), 0.01);
  EXPECT_EQ(vtkPointCloudQuality::GetCompletenessRadius(2), 0.02);
  EXPECT_TRUE(std::isnan(vtkPointCloudQuality::GetCompletenessRadius(3)));
  vtkNew<vtkPointCloudQuality> q;
  EXPECT_EQ(q->GetNumberOfSurfaceSamples(), 100000);
  EXPECT_EQ(q->GetRandomSeed(), 1);
  EXPECT_EQ(q->GetOutlierDistance(), 0.01);
  EXPECT_EQ(q->GetHoleDistance(), 0.01);
  q->SetNumberOfSurfaceSamples(10);
  EXPECT_EQ(q->GetNumberOfSurfaceSamples(), 1000);
  q->SetNumberOfSurfaceSamples(100000000);
  EXPECT_EQ(q->GetNumberOfSurfaceSamples(), 10000000);
  EXPECT_TRUE(std::isnan(q->GetCompleteness(-1)));
}

} // namespace

namespace
{
// The square [-1, 1]^2 in the plane z = 0 as a grid of 20 x 20 squares (two triangles each),
// with shared corners or, as a triangle soup, with three corners of its own per triangle.
vtkSmartPointer<vtkPolyData> MakeSquare(bool soup)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> triangles;
  const auto corner = [](int i, int j) {
    return std::array<double, 3>{ -1.0 + 0.1 * i, -1.0 + 0.1 * j, 0.0 };
  };
  for (int j = 0; j <= 20 && !soup; ++j)
  {
    for (int i = 0; i <= 20; ++i)
    {
      points->InsertNextPoint(corner(i, j).data());
    }
  }
  for (int j = 0; j < 20; ++j)
  {
    for (int i = 0; i < 20; ++i)
    {
      const std::array<int, 2> quad[4] = { { i, j }, { i + 1, j }, { i + 1, j + 1 }, { i, j + 1 } };
      for (const std::array<int, 3>& t :
        { std::array<int, 3>{ 0, 1, 2 }, std::array<int, 3>{ 0, 2, 3 } })
      {
        vtkIdType ids[3];
        for (int k = 0; k < 3; ++k)
        {
          const auto& q = quad[t[k]];
          ids[k] = soup ? points->InsertNextPoint(corner(q[0], q[1]).data()) : q[1] * 21 + q[0];
        }
        triangles->InsertNextCell(3, ids);
      }
    }
  }
  auto square = vtkSmartPointer<vtkPolyData>::New();
  square->SetPoints(points);
  square->SetPolys(triangles);
  return square;
}
} // namespace

// Border growth: of the points whose nearest surface point is on the square's border, the
// farthest; a point high above the inside is far but not past the border. The same with the
// square as a triangle soup; a closed reference has no border (NaN).
TEST(PointCloudQuality, BorderGrowth)
{
  std::vector<std::array<double, 3>> xyz;
  for (int j = 0; j < 50; ++j)
  {
    for (int i = 0; i < 50; ++i)
    {
      xyz.push_back({ -0.98 + 0.04 * i, -0.98 + 0.04 * j, 0.0 });
    }
  }
  const double diagonal = 2.0 * std::sqrt(2.0);
  for (const bool soup : { false, true })
  {
    SCOPED_TRACE(soup ? "triangle soup" : "shared corners");
    auto inside = Measure(MakeCloud(xyz), MakeSquare(soup));
    EXPECT_EQ(inside->GetBorderGrowth(), 0.0);
    EXPECT_EQ(inside->GetNumberOfReferencePieces(), 1);
    auto past = xyz;
    past.push_back({ 1.05, 0.0, 0.0 });    // 0.05 past the edge x = 1
    past.push_back({ 0.5, 1.036, 0.048 }); // 0.06 from the edge y = 1
    past.push_back({ -1.03, -1.04, 0.0 }); // 0.05 from the corner
    past.push_back({ 0.0, 0.0, 0.2 });     // above the inside
    auto q = Measure(MakeCloud(past), MakeSquare(soup));
    EXPECT_NEAR(q->GetBorderGrowth(), 0.06 / diagonal, 1e-12);
    EXPECT_NEAR(q->GetAccuracyMax(), 0.2 / diagonal, 1e-12);
  }
  auto closed = Measure(MakeCloud(SpherePoints(1000, 71, 1.1)), MakeSphere());
  EXPECT_TRUE(std::isnan(closed->GetBorderGrowth()));
}

// Pieces: two spheres 0.5 apart are two pieces, and stay two with a few stray points; points
// on two spheres with a gap narrower than their spacing are one. The reference's pieces are
// counted from its triangles.
TEST(PointCloudQuality, Pieces)
{
  const auto shifted = [](std::vector<std::array<double, 3>> xyz, double dx)
  {
    for (auto& p : xyz)
    {
      p[0] += dx;
    }
    return xyz;
  };
  const auto both =
    [](std::vector<std::array<double, 3>> a, const std::vector<std::array<double, 3>>& b)
  {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  vtkNew<vtkPolyData> twoSpheres;
  {
    auto left = MakeSphere(), right = MakeSphere();
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> triangles;
    for (const auto& sphere : { std::make_pair(left, -1.25), std::make_pair(right, 1.25) })
    {
      const vtkIdType offset = points->GetNumberOfPoints();
      for (vtkIdType i = 0; i < sphere.first->GetNumberOfPoints(); ++i)
      {
        double x[3];
        sphere.first->GetPoint(i, x);
        points->InsertNextPoint(x[0] + sphere.second, x[1], x[2]);
      }
      vtkIdType npts;
      const vtkIdType* pts;
      vtkCellArray* polys = sphere.first->GetPolys();
      for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
      {
        std::vector<vtkIdType> ids(pts, pts + npts);
        for (vtkIdType& id : ids)
        {
          id += offset;
        }
        triangles->InsertNextCell(npts, ids.data());
      }
    }
    twoSpheres->SetPoints(points);
    twoSpheres->SetPolys(triangles);
  }
  const auto sphere = SpherePoints(20000, 72, 1.0);
  auto apart = both(shifted(sphere, -1.25), shifted(sphere, 1.25));
  auto q = Measure(MakeCloud(apart), twoSpheres);
  EXPECT_EQ(q->GetNumberOfPieces(), 2);
  EXPECT_EQ(q->GetNumberOfReferencePieces(), 2);
  for (int k = 0; k < 5; ++k)
  {
    apart.push_back({ 0.0, 0.3 * k, 2.0 });
  }
  EXPECT_EQ(Measure(MakeCloud(apart), twoSpheres)->GetNumberOfPieces(), 2);
  // Every point twice: the median nearest distance is 0, the link is taken over the others.
  EXPECT_EQ(Measure(MakeCloud(both(apart, apart)), twoSpheres)->GetNumberOfPieces(), 2);
  // 20000 random points on a unit sphere: nearest neighbours about 0.013 apart, joined within
  // 3 x that; a gap of 0.01 is bridged.
  auto touching = both(shifted(sphere, -1.005), shifted(sphere, 1.005));
  EXPECT_EQ(Measure(MakeCloud(touching), twoSpheres)->GetNumberOfPieces(), 1);
}
