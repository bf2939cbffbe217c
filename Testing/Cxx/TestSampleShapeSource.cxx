// vtkSampleShapeSource: every shape closed, manifold, of the documented topology and size,
// oriented outward, with unit normals, on its analytic surface.
#include "vtkSampleShapeSource.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFeatureEdges.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataConnectivityFilter.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

namespace
{

using Vec = std::array<double, 3>;

Vec Sub(const Vec& a, const Vec& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
double Dot(const Vec& a, const Vec& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec Cross(const Vec& a, const Vec& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
double Norm(const Vec& a)
{
  return std::sqrt(Dot(a, a));
}

struct Mesh
{
  std::vector<Vec> Points;
  std::vector<Vec> Normals;
  std::vector<std::array<vtkIdType, 3>> Triangles;
  double Diagonal = 0.0;
};

vtkSmartPointer<vtkPolyData> Generate(int shape, int resolution = 256)
{
  vtkNew<vtkSampleShapeSource> source;
  source->SetShape(shape);
  source->SetResolution(resolution);
  source->Update();
  return source->GetOutput();
}

Mesh ToMesh(vtkPolyData* pd)
{
  Mesh mesh;
  mesh.Points.resize(pd->GetNumberOfPoints());
  mesh.Normals.resize(pd->GetNumberOfPoints());
  vtkDataArray* normals = pd->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    pd->GetPoint(i, mesh.Points[i].data());
    normals->GetTuple(i, mesh.Normals[i].data());
  }
  vtkIdType npts;
  const vtkIdType* pts;
  vtkCellArray* polys = pd->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
  {
    EXPECT_EQ(npts, 3);
    mesh.Triangles.push_back({ pts[0], pts[1], pts[2] });
  }
  double b[6];
  pd->GetBounds(b);
  mesh.Diagonal = std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  return mesh;
}

// Checks shared by all shapes: closed and manifold, one piece, Euler characteristic, unit
// normals, triangles wound like the normals, positive volume. Returns the enclosed volume.
double CheckClosedOriented(
  vtkPolyData* pd, const Mesh& mesh, int eulerCharacteristic, int regions = 1)
{
  EXPECT_EQ(pd->GetNumberOfPolys(), static_cast<vtkIdType>(mesh.Triangles.size()));
  EXPECT_EQ(pd->GetNumberOfVerts() + pd->GetNumberOfLines() + pd->GetNumberOfStrips(), 0);
  EXPECT_STREQ(pd->GetPointData()->GetNormals()->GetName(), "Normals");
  EXPECT_EQ(pd->GetPoints()->GetDataType(), VTK_FLOAT);

  vtkNew<vtkFeatureEdges> edges;
  edges->SetInputData(pd);
  edges->BoundaryEdgesOn();
  edges->NonManifoldEdgesOn();
  edges->FeatureEdgesOff();
  edges->ManifoldEdgesOff();
  edges->Update();
  EXPECT_EQ(edges->GetOutput()->GetNumberOfCells(), 0) << "boundary or non-manifold edges";

  vtkNew<vtkPolyDataConnectivityFilter> connectivity;
  connectivity->SetInputData(pd);
  connectivity->SetExtractionModeToAllRegions();
  connectivity->Update();
  EXPECT_EQ(connectivity->GetNumberOfExtractedRegions(), regions);

  // Closed: E = 3F/2, so chi = V - E + F = V - F/2.
  const long long chi =
    static_cast<long long>(mesh.Points.size()) - static_cast<long long>(mesh.Triangles.size()) / 2;
  EXPECT_EQ(chi, eulerCharacteristic);

  double volume = 0.0;
  std::size_t against = 0;
  for (const auto& t : mesh.Triangles)
  {
    const Vec& a = mesh.Points[t[0]];
    const Vec& b = mesh.Points[t[1]];
    const Vec& c = mesh.Points[t[2]];
    volume += Dot(a, Cross(b, c)) / 6.0;
    const Vec n = Cross(Sub(b, a), Sub(c, a));
    const Vec& m0 = mesh.Normals[t[0]];
    const Vec& m1 = mesh.Normals[t[1]];
    const Vec& m2 = mesh.Normals[t[2]];
    const Vec mean = { m0[0] + m1[0] + m2[0], m0[1] + m1[1] + m2[1], m0[2] + m1[2] + m2[2] };
    against += Norm(n) > 1e-12 && Dot(n, mean) <= 0.0;
  }
  EXPECT_EQ(against, 0u) << "triangles wound against their point normals";
  for (const Vec& n : mesh.Normals)
  {
    EXPECT_NEAR(Norm(n), 1.0, 1e-6);
  }
  EXPECT_GT(volume, 0.0);
  return volume;
}

// Distance from x to the trefoil centre curve, by a coarse scan and a golden-section refinement.
double DistanceToTrefoilCurve(const Vec& x)
{
  auto curve = [](double t) -> Vec
  {
    return { std::sin(t) + 2.0 * std::sin(2.0 * t), std::cos(t) - 2.0 * std::cos(2.0 * t),
      -std::sin(3.0 * t) };
  };
  const int n = 2000;
  double bestT = 0.0;
  double best = 1e300;
  for (int i = 0; i < n; ++i)
  {
    const double t = 2.0 * M_PI * i / n;
    const double d = Norm(Sub(curve(t), x));
    if (d < best)
    {
      best = d;
      bestT = t;
    }
  }
  double lo = bestT - 2.0 * M_PI / n;
  double hi = bestT + 2.0 * M_PI / n;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < 60; ++it)
  {
    const double m1 = hi - g * (hi - lo);
    const double m2 = lo + g * (hi - lo);
    if (Norm(Sub(curve(m1), x)) < Norm(Sub(curve(m2), x)))
    {
      hi = m2;
    }
    else
    {
      lo = m1;
    }
  }
  return Norm(Sub(curve(0.5 * (lo + hi)), x));
}

Vec Centroid(const Mesh& mesh, const std::array<vtkIdType, 3>& t)
{
  const Vec& a = mesh.Points[t[0]];
  const Vec& b = mesh.Points[t[1]];
  const Vec& c = mesh.Points[t[2]];
  return { (a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0, (a[2] + b[2] + c[2]) / 3.0 };
}

} // namespace

TEST(SampleShapeSource, Names)
{
  EXPECT_STREQ(vtkSampleShapeSource::GetShapeName(vtkSampleShapeSource::SPHERE), "sphere");
  EXPECT_STREQ(vtkSampleShapeSource::GetShapeName(vtkSampleShapeSource::TORUS), "torus");
  EXPECT_STREQ(vtkSampleShapeSource::GetShapeName(vtkSampleShapeSource::TREFOIL_KNOT), "trefoil");
  EXPECT_STREQ(vtkSampleShapeSource::GetShapeName(vtkSampleShapeSource::TWO_LEGS), "twolegs");
  EXPECT_STREQ(vtkSampleShapeSource::GetShapeName(vtkSampleShapeSource::EARED_HEAD), "earedhead");
  EXPECT_STREQ(vtkSampleShapeSource::GetShapeName(vtkSampleShapeSource::FIN), "fin");
  EXPECT_STREQ(vtkSampleShapeSource::GetShapeName(vtkSampleShapeSource::HAND), "hand");
  EXPECT_STREQ(vtkSampleShapeSource::GetShapeName(vtkSampleShapeSource::FEET), "feet");
  EXPECT_STREQ(vtkSampleShapeSource::GetShapeName(vtkSampleShapeSource::MUG), "mug");
  EXPECT_STREQ(vtkSampleShapeSource::GetShapeName(vtkSampleShapeSource::CHAIR), "chair");
  EXPECT_STREQ(vtkSampleShapeSource::GetShapeName(vtkSampleShapeSource::TERRAIN), "terrain");
  EXPECT_STREQ(vtkSampleShapeSource::GetShapeName(vtkSampleShapeSource::PIECES), "pieces");
  EXPECT_EQ(vtkSampleShapeSource::GetShapeName(12), nullptr);
  EXPECT_EQ(vtkSampleShapeSource::GetShapeName(-1), nullptr);
  vtkNew<vtkSampleShapeSource> source;
  EXPECT_EQ(source->GetShape(), vtkSampleShapeSource::SPHERE);
  EXPECT_EQ(source->GetResolution(), 256);
  for (int s = 0; s < 12; ++s)
  {
    EXPECT_TRUE(source->SetShapeByName(vtkSampleShapeSource::GetShapeName(s)));
    EXPECT_EQ(source->GetShape(), s);
    EXPECT_EQ(vtkSampleShapeSource::IsImplicitShape(s),
      s >= vtkSampleShapeSource::TWO_LEGS && s != vtkSampleShapeSource::TERRAIN);
  }
  EXPECT_TRUE(std::isnan(vtkSampleShapeSource::EvaluateImplicitFunction(
    vtkSampleShapeSource::SPHERE, std::array<double, 3>{ 0, 0, 0 }.data())));
  EXPECT_FALSE(source->SetShapeByName("cube"));
  EXPECT_FALSE(source->SetShapeByName("Sphere"));
  EXPECT_FALSE(source->SetShapeByName(nullptr));
  EXPECT_EQ(source->GetShape(), vtkSampleShapeSource::PIECES);
}

TEST(SampleShapeSource, Sphere)
{
  auto pd = Generate(vtkSampleShapeSource::SPHERE);
  const Mesh mesh = ToMesh(pd);
  EXPECT_EQ(mesh.Triangles.size(), 2u * 256u * 126u);
  const double volume = CheckClosedOriented(pd, mesh, 2);
  // Inscribed polyhedron: slightly less than 4/3 pi.
  EXPECT_LT(volume, 4.0 / 3.0 * M_PI);
  EXPECT_GT(volume, 4.0 / 3.0 * M_PI * (1.0 - 1e-3));
  for (std::size_t i = 0; i < mesh.Points.size(); ++i)
  {
    const Vec& p = mesh.Points[i];
    ASSERT_NEAR(Norm(p), 1.0, 1e-6);
    // Normals point away from the centre.
    EXPECT_GT(Dot(mesh.Normals[i], p), 0.9999);
  }
  double faceting = 0.0;
  for (const auto& t : mesh.Triangles)
  {
    faceting = std::max(faceting, 1.0 - Norm(Centroid(mesh, t)));
  }
  std::cout << "sphere: " << mesh.Triangles.size() << " triangles, faceting "
            << 100.0 * faceting / mesh.Diagonal << " % of the diagonal\n";
  EXPECT_LT(faceting, 1e-4 * mesh.Diagonal);
}

TEST(SampleShapeSource, Torus)
{
  auto pd = Generate(vtkSampleShapeSource::TORUS);
  const Mesh mesh = ToMesh(pd);
  EXPECT_EQ(mesh.Triangles.size(), 2u * 256u * 128u);
  const double volume = CheckClosedOriented(pd, mesh, 0);
  const double exact = 2.0 * M_PI * M_PI * 1.0 * 0.35 * 0.35;
  EXPECT_NEAR(volume, exact, 2e-3 * exact);
  double b[6];
  pd->GetBounds(b);
  EXPECT_NEAR(b[0], -1.35, 1e-3);
  EXPECT_NEAR(b[1], 1.35, 1e-3);
  EXPECT_NEAR(b[4], -0.35, 1e-3);
  EXPECT_NEAR(b[5], 0.35, 1e-3);
  auto tubeOffset = [](const Vec& p)
  {
    const double rho = std::hypot(p[0], p[1]);
    return Vec{ p[0] - p[0] / rho, p[1] - p[1] / rho, p[2] }; // from the core circle
  };
  for (std::size_t i = 0; i < mesh.Points.size(); ++i)
  {
    const Vec off = tubeOffset(mesh.Points[i]);
    ASSERT_NEAR(Norm(off), 0.35, 1e-6);
    EXPECT_GT(Dot(mesh.Normals[i], off) / 0.35, 0.9999);
  }
  double faceting = 0.0;
  for (const auto& t : mesh.Triangles)
  {
    faceting = std::max(faceting, 0.35 - Norm(tubeOffset(Centroid(mesh, t))));
  }
  std::cout << "torus: " << mesh.Triangles.size() << " triangles, faceting "
            << 100.0 * faceting / mesh.Diagonal << " % of the diagonal\n";
  EXPECT_LT(faceting, 1e-4 * mesh.Diagonal);
}

TEST(SampleShapeSource, TrefoilKnot)
{
  auto pd = Generate(vtkSampleShapeSource::TREFOIL_KNOT);
  const Mesh mesh = ToMesh(pd);
  EXPECT_EQ(mesh.Triangles.size(), 2u * 1024u * 64u);
  const double volume = CheckClosedOriented(pd, mesh, 0);
  // A tube around a curve of length L encloses pi r^2 L; L = 28.8263 (numerical quadrature).
  const double exact = M_PI * 0.25 * 0.25 * 28.8263;
  EXPECT_NEAR(volume, exact, 2e-3 * exact);
  double faceting = 0.0;
  for (std::size_t k = 0; k < mesh.Points.size(); k += 97)
  {
    ASSERT_NEAR(DistanceToTrefoilCurve(mesh.Points[k]), 0.25, 1e-6);
  }
  for (std::size_t k = 0; k < mesh.Triangles.size(); k += 97)
  {
    faceting = std::max(faceting, 0.25 - DistanceToTrefoilCurve(Centroid(mesh, mesh.Triangles[k])));
  }
  std::cout << "trefoil: " << mesh.Triangles.size() << " triangles, faceting "
            << 100.0 * faceting / mesh.Diagonal << " % of the diagonal\n";
  EXPECT_LT(faceting, 1e-4 * mesh.Diagonal);
}

namespace
{
// An implicit shape's contour: the distance of the triangle centroids from the zero set, to
// first order |f| / |grad f|, below `faceting` times the diagonal; normals along the function's
// gradient (outward).
void CheckImplicitSurface(int shape, const Mesh& mesh, double faceting)
{
  const auto f = [shape](const Vec& x)
  { return vtkSampleShapeSource::EvaluateImplicitFunction(shape, x.data()); };
  double largest = 0.0;
  for (const auto& t : mesh.Triangles)
  {
    const Vec c = Centroid(mesh, t);
    Vec g;
    for (int k = 0; k < 3; ++k)
    {
      Vec q = c;
      q[k] += 1e-6;
      const double fp = f(q);
      q[k] -= 2e-6;
      g[k] = (fp - f(q)) / 2e-6;
    }
    largest = std::max(largest, std::abs(f(c)) / Norm(g));
  }
  std::cout << vtkSampleShapeSource::GetShapeName(shape) << ": faceting "
            << 100.0 * largest / mesh.Diagonal << " % of the diagonal\n";
  EXPECT_LT(largest, faceting * mesh.Diagonal);
  std::size_t against = 0;
  for (std::size_t i = 0; i < mesh.Points.size(); i += 13)
  {
    Vec q = mesh.Points[i];
    for (int c = 0; c < 3; ++c)
    {
      q[c] += 1e-4 * mesh.Normals[i][c];
    }
    against += f(q) <= f(mesh.Points[i]);
  }
  EXPECT_EQ(against, 0u) << "normals against the gradient";
}
} // namespace

TEST(SampleShapeSource, TwoLegs)
{
  auto pd = Generate(vtkSampleShapeSource::TWO_LEGS);
  const Mesh mesh = ToMesh(pd);
  std::cout << "twolegs: " << mesh.Triangles.size() << " triangles\n";
  EXPECT_GE(mesh.Triangles.size(), 50000u);
  EXPECT_LE(mesh.Triangles.size(), 150000u);
  CheckClosedOriented(pd, mesh, 2);
  double b[6];
  pd->GetBounds(b);
  EXPECT_NEAR(b[4], 0.0, 0.01); // standing on z = 0
  EXPECT_NEAR(b[5], 1.8, 0.01);
  EXPECT_NEAR(b[0], -0.40, 0.01);
  EXPECT_NEAR(b[1], 0.40, 0.01);
  // The narrow gap between the legs: nothing within 0.04 of the plane x = 0 below the crotch,
  // while both legs are there.
  std::size_t inGap = 0, left = 0, right = 0;
  for (const Vec& p : mesh.Points)
  {
    if (p[2] < 0.7)
    {
      inGap += std::abs(p[0]) < 0.04;
      left += p[0] < -0.04;
      right += p[0] > 0.04;
    }
  }
  EXPECT_EQ(inGap, 0u);
  EXPECT_GT(left, 5000u);
  EXPECT_GT(right, 5000u);
  // The largest faceting is at the arch of the crotch (radius about 0.05).
  CheckImplicitSurface(vtkSampleShapeSource::TWO_LEGS, mesh, 2.5e-4);
}

TEST(SampleShapeSource, ResolutionAndDeterminism)
{
  // The triangle count follows Resolution^2, and the same settings give the same mesh.
  auto coarse = Generate(vtkSampleShapeSource::TWO_LEGS, 64);
  auto again = Generate(vtkSampleShapeSource::TWO_LEGS, 64);
  auto fine = Generate(vtkSampleShapeSource::TWO_LEGS, 128);
  const double ratio = double(fine->GetNumberOfPolys()) / coarse->GetNumberOfPolys();
  EXPECT_NEAR(ratio, 4.0, 0.2);
  ASSERT_EQ(coarse->GetNumberOfPoints(), again->GetNumberOfPoints());
  for (vtkIdType i = 0; i < coarse->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    coarse->GetPoint(i, p);
    again->GetPoint(i, q);
    ASSERT_EQ(p[0], q[0]);
    ASSERT_EQ(p[1], q[1]);
    ASSERT_EQ(p[2], q[2]);
  }
  const Mesh mesh = ToMesh(Generate(vtkSampleShapeSource::TREFOIL_KNOT, 16));
  EXPECT_EQ(mesh.Triangles.size(), 2u * 64u * 8u);
}

// The shapes with thin parts: closed, one piece, oriented, on their implicit surface, of the
// documented size, with the thin parts as thin as documented (the ears, the fin, the mug's
// wall, the chair's legs; no surface between two fingers; the soles and the chair's feet on the
// floor).
TEST(SampleShapeSource, ThinParts)
{
  for (const int shape :
    { vtkSampleShapeSource::EARED_HEAD, vtkSampleShapeSource::FIN, vtkSampleShapeSource::HAND,
      vtkSampleShapeSource::FEET, vtkSampleShapeSource::MUG, vtkSampleShapeSource::CHAIR })
  {
    SCOPED_TRACE(vtkSampleShapeSource::GetShapeName(shape));
    auto pd = Generate(shape);
    const Mesh mesh = ToMesh(pd);
    std::cout << vtkSampleShapeSource::GetShapeName(shape) << ": " << mesh.Triangles.size()
              << " triangles, diagonal " << mesh.Diagonal << "\n";
    EXPECT_GE(mesh.Triangles.size(), 30000u);
    EXPECT_LE(mesh.Triangles.size(), 600000u);
    // The mug's handle makes a hole through it (genus 1); the others are spheres topologically.
    CheckClosedOriented(pd, mesh, shape == vtkSampleShapeSource::MUG ? 0 : 2);
    // The largest faceting is at the thinnest rims and the webs between fingers and palm.
    CheckImplicitSurface(shape, mesh, 5e-4);
    double b[6];
    pd->GetBounds(b);
    // The thickness of the thin part: the largest |y| of the ears above the head, the spread
    // of the fin's radii, the gaps between the fingers, the height of the soles.
    double thin = 0.0;
    std::size_t count = 0;
    for (const Vec& p : mesh.Points)
    {
      switch (shape)
      {
        case vtkSampleShapeSource::EARED_HEAD:
          if (p[2] > 1.0)
          {
            thin = std::max(thin, 2.0 * std::abs(p[1]));
            ++count;
          }
          break;
        case vtkSampleShapeSource::FIN:
          thin = std::max(thin, 2.0 * std::abs(Norm(p) - 1.0));
          ++count;
          break;
        case vtkSampleShapeSource::MUG:
          // The wall, away from the handle and the bottom.
          if (p[2] > 0.2 && p[2] < 0.7 && std::abs(p[1]) > 0.1)
          {
            thin = std::max(thin, 2.0 * std::abs(std::hypot(p[0], p[1]) - 0.35));
            ++count;
          }
          break;
        case vtkSampleShapeSource::CHAIR:
          // The legs, below the seat.
          if (p[2] > 0.1 && p[2] < 0.35)
          {
            thin = std::max(thin, 2.0 * std::hypot(std::abs(p[0]) - 0.21, std::abs(p[1]) - 0.21));
            ++count;
          }
          break;
        case vtkSampleShapeSource::HAND:
          // Between two fingers (x = -0.2, midway between the first two) at z = 0.8: no surface.
          count += p[2] > 0.75 && p[2] < 0.85 && std::abs(p[0] + 0.2) < 0.01;
          break;
        default:
          count += p[2] < 0.005;
          break;
      }
    }
    switch (shape)
    {
      case vtkSampleShapeSource::EARED_HEAD:
        EXPECT_NEAR(thin, 0.029, 0.002);
        EXPECT_NEAR(b[5], 1.5845, 0.002);
        EXPECT_GT(count, 5000u);
        break;
      case vtkSampleShapeSource::FIN:
        EXPECT_NEAR(thin, 0.03, 0.002);
        EXPECT_NEAR(b[1], std::sin(M_PI / 3.0) + 0.015, 0.005);
        break;
      case vtkSampleShapeSource::MUG:
        EXPECT_NEAR(thin, 0.03, 0.002);
        EXPECT_NEAR(b[5], 0.815, 0.002);
        EXPECT_GT(count, 5000u);
        break;
      case vtkSampleShapeSource::CHAIR:
        EXPECT_NEAR(thin, 0.044, 0.002);
        EXPECT_NEAR(b[4], 0.0, 0.002);
        EXPECT_GT(count, 1000u);
        break;
      case vtkSampleShapeSource::HAND:
        EXPECT_EQ(count, 0u);
        EXPECT_NEAR(b[5], 1.195, 0.01);
        break;
      default:
        EXPECT_NEAR(b[4], 0.0, 0.002);
        EXPECT_GT(count, 500u); // the soles
        break;
    }
  }
}

// The terrain: an open grid, one piece with one border (a disc: chi = V - E + F = 1), every
// triangle wound along its normals, which point up and match the grid's slopes; its faceting
// measured against a finer grid.
TEST(SampleShapeSource, Terrain)
{
  auto pd = Generate(vtkSampleShapeSource::TERRAIN);
  const Mesh mesh = ToMesh(pd);
  const std::size_t side = 257;
  ASSERT_EQ(mesh.Points.size(), side * side);
  EXPECT_EQ(mesh.Triangles.size(), 2u * 256u * 256u);
  EXPECT_EQ(pd->GetPoints()->GetDataType(), VTK_FLOAT);

  vtkNew<vtkFeatureEdges> edges;
  edges->SetInputData(pd);
  edges->BoundaryEdgesOn();
  edges->NonManifoldEdgesOff();
  edges->FeatureEdgesOff();
  edges->ManifoldEdgesOff();
  edges->Update();
  EXPECT_EQ(edges->GetOutput()->GetNumberOfCells(), 4 * 256);
  edges->BoundaryEdgesOff();
  edges->NonManifoldEdgesOn();
  edges->Update();
  EXPECT_EQ(edges->GetOutput()->GetNumberOfCells(), 0);
  // E = (3F + border) / 2.
  const long long faces = static_cast<long long>(mesh.Triangles.size());
  EXPECT_EQ(static_cast<long long>(mesh.Points.size()) - (3 * faces + 4 * 256) / 2 + faces, 1);

  std::size_t against = 0;
  for (const auto& t : mesh.Triangles)
  {
    const Vec n =
      Cross(Sub(mesh.Points[t[1]], mesh.Points[t[0]]), Sub(mesh.Points[t[2]], mesh.Points[t[0]]));
    against += Dot(n, mesh.Normals[t[0]]) <= 0.0 || n[2] <= 0.0;
  }
  EXPECT_EQ(against, 0u);
  double steepest = 0.0, worstNormal = 0.0, low = 1e9, high = -1e9;
  for (std::size_t j = 1; j + 1 < side; ++j)
  {
    for (std::size_t i = 1; i + 1 < side; ++i)
    {
      const Vec& p = mesh.Points[j * side + i];
      EXPECT_NEAR(p[0], -1.0 + 2.0 * i / 256.0, 1e-6);
      EXPECT_NEAR(p[1], -1.0 + 2.0 * j / 256.0, 1e-6);
      low = std::min(low, p[2]);
      high = std::max(high, p[2]);
      // Central differences of the grid against the normal.
      const double step = 2.0 * 2.0 / 256.0;
      Vec slope = { -(mesh.Points[j * side + i + 1][2] - mesh.Points[j * side + i - 1][2]) / step,
        -(mesh.Points[(j + 1) * side + i][2] - mesh.Points[(j - 1) * side + i][2]) / step, 1.0 };
      const double length = Norm(slope);
      const Vec& n = mesh.Normals[j * side + i];
      EXPECT_NEAR(Norm(n), 1.0, 1e-6);
      worstNormal = std::max(worstNormal, 1.0 - Dot(n, slope) / length);
      steepest = std::max(steepest, std::acos(n[2]) * 180.0 / M_PI);
    }
  }
  std::cout << "terrain: heights " << low << " to " << high << ", steepest " << steepest
            << " degrees, worst 1 - cos(normal, grid slope) " << worstNormal << "\n";
  EXPECT_LT(worstNormal, 1e-3);
  EXPECT_GT(steepest, 55.0);
  EXPECT_LT(steepest, 65.0);
  EXPECT_GT(high - low, 0.4);
  EXPECT_LT(high - low, 0.7);

  // Faceting: each triangle's centroid against a grid 4 x finer (whose own faceting is 16 x
  // smaller), whose vertices on the coarser grid coincide with the coarser ones.
  const Mesh fine = ToMesh(Generate(vtkSampleShapeSource::TERRAIN, 1024));
  const std::size_t fineSide = 1025;
  const auto fineHeight = [&](double x, double y)
  {
    const double u = (x + 1.0) * 512.0, v = (y + 1.0) * 512.0;
    const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(u), 1023);
    const std::size_t j = std::min<std::size_t>(static_cast<std::size_t>(v), 1023);
    const double s = u - i, t = v - j;
    const double za = fine.Points[j * fineSide + i][2], zb = fine.Points[j * fineSide + i + 1][2];
    const double zc = fine.Points[(j + 1) * fineSide + i][2];
    const double zd = fine.Points[(j + 1) * fineSide + i + 1][2];
    // Triangles (a, b, d) below the diagonal (s >= t) and (a, d, c) above it.
    return s >= t ? za + s * (zb - za) + t * (zd - zb) : za + t * (zc - za) + s * (zd - zc);
  };
  double faceting = 0.0;
  for (std::size_t j = 0; j < side; ++j)
  {
    for (std::size_t i = 0; i < side; ++i)
    {
      EXPECT_NEAR(mesh.Points[j * side + i][2], fine.Points[4 * j * fineSide + 4 * i][2], 1e-6);
    }
  }
  for (const auto& t : mesh.Triangles)
  {
    const Vec c = Centroid(mesh, t);
    faceting = std::max(faceting, std::abs(c[2] - fineHeight(c[0], c[1])));
  }
  std::cout << "terrain: faceting " << 100.0 * faceting / mesh.Diagonal << " % of the diagonal\n";
  EXPECT_LT(faceting, 2e-4 * mesh.Diagonal);
}

// The pieces: five closed pieces, each a sphere topologically (chi 2 each), with the gaps
// between them empty.
TEST(SampleShapeSource, Pieces)
{
  auto pd = Generate(vtkSampleShapeSource::PIECES);
  const Mesh mesh = ToMesh(pd);
  CheckClosedOriented(pd, mesh, 10, 5);
  CheckImplicitSurface(vtkSampleShapeSource::PIECES, mesh, 5e-4);
  double b[6];
  pd->GetBounds(b);
  EXPECT_NEAR(b[0], -1.1, 0.002);
  EXPECT_NEAR(b[1], 1.18, 0.002);
  EXPECT_NEAR(b[4], 0.0, 0.002);
  EXPECT_NEAR(b[5], 0.4, 0.002);
  const double gaps[4][2] = { { -0.7, -0.67 }, { -0.27, -0.22 }, { 0.18, 0.26 }, { 0.66, 0.78 } };
  for (const auto& gap : gaps)
  {
    std::size_t inside = 0, near = 0;
    for (const Vec& p : mesh.Points)
    {
      inside += p[0] > gap[0] + 0.002 && p[0] < gap[1] - 0.002;
      near += std::abs(p[0] - gap[0]) < 0.002 || std::abs(p[0] - gap[1]) < 0.002;
    }
    EXPECT_EQ(inside, 0u) << "gap " << gap[0] << " to " << gap[1];
    EXPECT_GT(near, 100u) << "the faces on both sides of the gap";
  }
}
