// The PN triangle kernel on geometry with a known answer: corners and corner normals interpolated,
// flat triangles reproduced exactly, points on a sphere kept close to it, shared edges shared.
#include "Kernels/PNTriangle.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

namespace
{

// Three points on the sphere of radius r about the origin, around the direction `axis`, forming
// an equilateral triangle of edge about `edge`, and the patch of their exact normals.
struct SphereTriangle
{
  Eigen::Vector3d P[3];
  Eigen::Vector3d N[3];
  SphereTriangle(double r, double edge, const Eigen::Vector3d& axis)
  {
    const Eigen::Vector3d a = axis.normalized();
    const Eigen::Vector3d u = a.unitOrthogonal();
    const Eigen::Vector3d v = a.cross(u);
    // Corners at polar angle alpha from the axis: chord between corners = sqrt(3) r sin(alpha).
    const double alpha = std::asin(edge / (std::sqrt(3.0) * r));
    for (int i = 0; i < 3; ++i)
    {
      const double phi = 2.0 * M_PI * i / 3.0 + 0.3;
      this->N[i] = std::cos(alpha) * a + std::sin(alpha) * (std::cos(phi) * u + std::sin(phi) * v);
      this->P[i] = r * this->N[i];
    }
  }
  pcc::PNTriangle Patch() const { return pcc::PNTriangle(P[0], P[1], P[2], N[0], N[1], N[2]); }
};

TEST(PNTriangle, CornersAndCornerNormalsAreInterpolated)
{
  const Eigen::Vector3d p[3] = { { 0.1, 0.2, 0.3 }, { 1.2, 0.1, 0.4 }, { 0.4, 1.1, -0.2 } };
  const Eigen::Vector3d n[3] = { Eigen::Vector3d(0.1, -0.2, 1.0).normalized(),
    Eigen::Vector3d(0.5, 0.1, 1.0).normalized(), Eigen::Vector3d(-0.3, 0.6, 1.0).normalized() };
  const pcc::PNTriangle patch(p[0], p[1], p[2], n[0], n[1], n[2]);
  const double corners[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  for (int i = 0; i < 3; ++i)
  {
    const double* b = corners[i];
    EXPECT_LT((patch.Position(b[0], b[1], b[2]) - p[i]).norm(), 1e-15) << i;
    Eigen::Vector3d normal;
    ASSERT_TRUE(patch.Normal(b[0], b[1], b[2], normal)) << i;
    EXPECT_LT((normal - n[i]).norm(), 1e-15) << i;
  }
  // The reduced centre is the cubic at (1/3, 1/3, 1/3), and it is off the flat triangle.
  const Eigen::Vector3d centre = patch.Centre();
  EXPECT_LT((patch.Position(1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0) - centre).norm(), 1e-15);
  EXPECT_GT((centre - (p[0] + p[1] + p[2]) / 3.0).norm(), 1e-3);
}

TEST(PNTriangle, FlatTriangleWithEqualNormalsIsTheFlatTriangle)
{
  // A tilted plane through (1, 2, 3) with normal m; corners on it, all normals m.
  const Eigen::Vector3d m = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  const Eigen::Vector3d u = m.unitOrthogonal();
  const Eigen::Vector3d v = m.cross(u);
  const Eigen::Vector3d o(1.0, 2.0, 3.0);
  const Eigen::Vector3d p[3] = { o + 0.1 * u - 0.2 * v, o + 1.3 * u + 0.1 * v,
    o + 0.2 * u + 0.9 * v };
  const pcc::PNTriangle patch(p[0], p[1], p[2], m, m, m);
  EXPECT_LT((patch.Centre() - (p[0] + p[1] + p[2]) / 3.0).norm(), 1e-15);
  const double b[4][3] = { { 0.2, 0.3, 0.5 }, { 0.5, 0.5, 0.0 }, { 0.7, 0.1, 0.2 },
    { 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0 } };
  for (const auto& w : b)
  {
    const Eigen::Vector3d linear = w[0] * p[0] + w[1] * p[1] + w[2] * p[2];
    EXPECT_LT((patch.Position(w[0], w[1], w[2]) - linear).norm(), 1e-15);
    Eigen::Vector3d normal;
    ASSERT_TRUE(patch.Normal(w[0], w[1], w[2], normal));
    EXPECT_LT((normal - m).norm(), 1e-15);
  }

  // The plane z = 0.25 with axis-aligned normals: every w_ij is exactly 0, so the centre is on
  // the plane bit for bit.
  const Eigen::Vector3d z(0.0, 0.0, 1.0);
  const pcc::PNTriangle axial(Eigen::Vector3d(0.1, 0.7, 0.25), Eigen::Vector3d(0.9, 0.3, 0.25),
    Eigen::Vector3d(0.4, 1.6, 0.25), z, z, z);
  EXPECT_EQ(axial.Centre()[2], 0.25);
}

TEST(PNTriangle, CentreOfASphereTriangleStaysOnTheSphere)
{
  // Radial error of the centre relative to edge^2 / r: the PN centre deviates from the sphere at
  // fourth order in the edge, so the ratio falls 4 times per halving of the edge (measured: 2.6e-5
  // at edge/r = 0.025, 1.0e-4 at 0.05, 4.2e-4 at 0.1, 6.8e-3 at 0.4), where the flat centroid is
  // off by edge^2 / (6 r).
  const double edges[4] = { 0.025, 0.05, 0.1, 0.4 };
  for (double r : { 1.0, 7.5 })
  {
    double previous = 0.0;
    for (double e : edges)
    {
      const SphereTriangle t(r, e * r, Eigen::Vector3d(0.2, -0.4, 1.0));
      const pcc::PNTriangle patch = t.Patch();
      const double scale = (e * r) * (e * r) / r;
      const double error = std::abs(patch.Centre().norm() - r) / scale;
      EXPECT_LT(error, e <= 0.1 ? 1e-3 : 1e-2) << "r " << r << " edge " << e;
      const double flat = std::abs(((t.P[0] + t.P[1] + t.P[2]) / 3.0).norm() - r) / scale;
      EXPECT_NEAR(flat, 1.0 / 6.0, 0.01) << "r " << r << " edge " << e;
      if (e == 0.05 || e == 0.1)
      {
        EXPECT_NEAR(error / previous, 4.0, 0.1) << "r " << r << " edge " << e;
      }
      previous = error;

      // Elsewhere on the patch too, and the normal patch follows the sphere's normal.
      const double b[3][3] = { { 0.5, 0.5, 0.0 }, { 0.2, 0.3, 0.5 }, { 0.8, 0.1, 0.1 } };
      for (const auto& w : b)
      {
        const Eigen::Vector3d x = patch.Position(w[0], w[1], w[2]);
        EXPECT_LT(std::abs(x.norm() - r) / scale, 1e-2) << "r " << r << " edge " << e;
        Eigen::Vector3d normal;
        ASSERT_TRUE(patch.Normal(w[0], w[1], w[2], normal));
        EXPECT_LT((normal - x.normalized()).norm(), 5e-3 * e) << "r " << r << " edge " << e;
      }
    }
  }
}

TEST(PNTriangle, NeighbouringTrianglesShareTheirEdgeCurve)
{
  // The edge curve depends only on the edge's two corners and normals: the patch is continuous
  // across a shared edge.
  const Eigen::Vector3d a(0.0, 0.0, 0.0);
  const Eigen::Vector3d b(1.0, 0.1, 0.2);
  const Eigen::Vector3d na = Eigen::Vector3d(-0.2, 0.1, 1.0).normalized();
  const Eigen::Vector3d nb = Eigen::Vector3d(0.3, 0.0, 1.0).normalized();
  const pcc::PNTriangle left(
    a, b, Eigen::Vector3d(0.5, 0.9, 0.1), na, nb, Eigen::Vector3d(0.0, 0.3, 1.0).normalized());
  const pcc::PNTriangle right(
    b, a, Eigen::Vector3d(0.4, -0.8, 0.3), nb, na, Eigen::Vector3d(0.1, -0.4, 1.0).normalized());
  for (double s : { 0.1, 0.35, 0.5, 0.8 })
  {
    EXPECT_LT((left.Position(1.0 - s, s, 0.0) - right.Position(s, 1.0 - s, 0.0)).norm(), 1e-15);
    Eigen::Vector3d nl;
    Eigen::Vector3d nr;
    ASSERT_TRUE(left.Normal(1.0 - s, s, 0.0, nl));
    ASSERT_TRUE(right.Normal(s, 1.0 - s, 0.0, nr));
    EXPECT_LT((nl - nr).norm(), 1e-15);
  }
}

TEST(PNTriangle, OppositeNormalsGiveNoNormal)
{
  // Two corners with opposite normals cancel at their edge's midpoint: Normal reports it.
  const Eigen::Vector3d z(0.0, 0.0, 1.0);
  const pcc::PNTriangle patch(
    Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), z, -z, z);
  Eigen::Vector3d normal(7.0, 7.0, 7.0);
  EXPECT_FALSE(patch.Normal(0.5, 0.5, 0.0, normal));
  EXPECT_EQ(normal, Eigen::Vector3d(7.0, 7.0, 7.0));
  EXPECT_TRUE(patch.Normal(1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0, normal));
}

} // namespace
