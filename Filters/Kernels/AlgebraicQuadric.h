// A general algebraic quadric fitted to oriented points over a wide support, and the projection
// onto it: the composite's last step moves the particles that the passes extrapolated far from
// the scan onto it (vtkIterativeConsolidation, docs/ALGORITHM.md "The far particles' projection").
// Header-only, no VTK.
//
// Q(u) = c0 x^2 + c1 y^2 + c2 z^2 + c3 xy + c4 xz + c5 yz + c6 x + c7 y + c8 z + c9, in the
// coordinates u = (x, y, z) = (p - q) / R of a query point q and the support radius R (so every
// monomial is below 1 in size and the equations stay well conditioned). Weighted least squares, as
// the APSS sphere (Kernels/APSS.h) but with all ten coefficients: each point asks Q(u_i) = 0 and
// grad Q(u_i) = n_i, its unit normal (four equations, weight w_i = confidence x APSSWeight(r^2,
// R^2)); the gradient equations fix the scale, so near the points Q is about the signed distance
// over R. Why ten coefficients: a sphere has one curvature and a height quadric (APSSQuadricFit)
// is a graph over one plane, flatter than a circle far from its axis; this one holds a cylinder,
// a sphere and a plane exactly, so fitted to a tube's scanned sides over a support as wide as the
// tube it closes the circle that they lie on.
// Degenerate (Valid false): fewer than AlgebraicQuadricMinimumPoints weighted points, equations
// that do not fix all ten coefficients (smallest eigenvalue of the normal matrix at or below
// AlgebraicQuadricEigenRatio x the largest: points on a plane or a line leave the quadratic
// terms across it free), or anything not finite.
#ifndef pcc_AlgebraicQuadric_h
#define pcc_AlgebraicQuadric_h

#include "APSS.h"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace pcc
{

/// Fewest points with positive weight of AlgebraicQuadricFit: ten coefficients, four equations a
/// point, and a margin against points that only just pin them down.
constexpr int AlgebraicQuadricMinimumPoints = 10;

/// Smallest eigenvalue of the normal equations relative to the largest at or below which the fit
/// gives up (1e-6 in the singular values of the weighted equations).
constexpr double AlgebraicQuadricEigenRatio = 1e-12;

/// Newton steps of AlgebraicQuadricResult::Project, and the value (over |grad Q|, in units of
/// R) below which its end point counts as on the quadric.
constexpr int AlgebraicQuadricNewtonSteps = 6;
constexpr double AlgebraicQuadricProjectionTolerance = 1e-9;

/// The fitted quadric around Origin with support Radius.
struct AlgebraicQuadricResult
{
  bool Valid = false;
  int NumberOfPoints = 0; ///< points with positive weight
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Radius = 1.0;
  double C[10] = {};
  /// Radius x the weighted RMS of Q over the fitted points: about their RMS distance from the
  /// quadric (world units), how well it describes them.
  double Residual = 0.0;

  /// Q and its gradient at the scaled coordinates y (u above).
  double Value(const double y[3]) const
  {
    return this->C[0] * y[0] * y[0] + this->C[1] * y[1] * y[1] + this->C[2] * y[2] * y[2] +
      this->C[3] * y[0] * y[1] + this->C[4] * y[0] * y[2] + this->C[5] * y[1] * y[2] +
      this->C[6] * y[0] + this->C[7] * y[1] + this->C[8] * y[2] + this->C[9];
  }
  void Gradient(const double y[3], double g[3]) const
  {
    g[0] = 2.0 * this->C[0] * y[0] + this->C[3] * y[1] + this->C[4] * y[2] + this->C[6];
    g[1] = 2.0 * this->C[1] * y[1] + this->C[3] * y[0] + this->C[5] * y[2] + this->C[7];
    g[2] = 2.0 * this->C[2] * y[2] + this->C[4] * y[0] + this->C[5] * y[1] + this->C[8];
  }

  /**
   * The point of the quadric that Newton's steps along the gradient reach from x (world
   * coordinates), and the unit gradient there (the side of the input normals); `result` may be
   * x. False, with the outputs untouched, for an invalid fit, a vanishing gradient on the way, or
   * steps that do not end on the quadric.
   */
  bool Project(const double x[3], double result[3], double normal[3]) const
  {
    if (!this->Valid)
    {
      return false;
    }
    double y[3];
    for (int c = 0; c < 3; ++c)
    {
      y[c] = (x[c] - this->Origin[c]) / this->Radius;
    }
    double g[3];
    for (int step = 0; step < AlgebraicQuadricNewtonSteps; ++step)
    {
      this->Gradient(y, g);
      const double g2 = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
      if (!(g2 > 0.0) || !std::isfinite(g2))
      {
        return false;
      }
      const double value = this->Value(y);
      for (int c = 0; c < 3; ++c)
      {
        y[c] -= value * g[c] / g2;
      }
    }
    this->Gradient(y, g);
    const double norm = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    // Negated: a NaN fails too.
    if (!(norm > 0.0) || !(std::abs(this->Value(y)) <= AlgebraicQuadricProjectionTolerance * norm))
    {
      return false;
    }
    for (int c = 0; c < 3; ++c)
    {
      result[c] = this->Origin[c] + this->Radius * y[c];
      normal[c] = g[c] / norm;
    }
    return true;
  }
};

/**
 * Fit the quadric around q to the oriented points that `candidates` lists (callable
 * candidates(f) calling f(index, xyz pointer), indices into `points`' normals and confidences,
 * as APSSFit takes them; points farther than `radius` get no weight).
 */
template<typename Candidates>
AlgebraicQuadricResult AlgebraicQuadricFit(
  const double q[3], const Candidates& candidates, const APSSPoints& points, double radius)
{
  using Vector10 = Eigen::Matrix<double, 10, 1>;
  using Matrix10 = Eigen::Matrix<double, 10, 10>;
  AlgebraicQuadricResult fit;
  std::copy_n(q, 3, fit.Origin);
  fit.Radius = radius;
  const double r2 = radius * radius;
  // The lower triangle of the normal equations, summed by hand: Eigen's rank updates were 2 % of
  // a consolidation. The value row is dense; each gradient row has four nonzero entries, at the
  // increasing columns `columns[axis]`, so their products land in the lower triangle in order
  // (`lower` holds the gradient rows' part).
  // The value rows' part apart (`valueRows`), for the residual: sum w Q(u_i)^2 = c^T valueRows c.
  double valueRows[10][10] = {};
  double lower[10][10] = {};
  double rhs[10] = {};
  double weights = 0.0;
  constexpr int columns[3][4] = { { 0, 3, 4, 6 }, { 1, 3, 5, 7 }, { 2, 4, 5, 8 } };
  candidates(
    [&](std::int64_t k, const double* p)
    {
      const double d[3] = { p[0] - q[0], p[1] - q[1], p[2] - q[2] };
      const double w = points.Factor(k) * APSSWeight(d[0] * d[0] + d[1] * d[1] + d[2] * d[2], r2);
      if (!(w > 0.0))
      {
        return;
      }
      ++fit.NumberOfPoints;
      weights += w;
      const double x = d[0] / radius, y = d[1] / radius, z = d[2] / radius;
      const double value[10] = { x * x, y * y, z * z, x * y, x * z, y * z, x, y, z, 1.0 };
      for (int r = 0; r < 10; ++r)
      {
        const double wr = w * value[r];
        for (int c = 0; c <= r; ++c)
        {
          valueRows[r][c] += wr * value[c];
        }
      }
      // d/dx, d/dy, d/dz of the value row at the columns above.
      const double slopes[3][4] = { { 2.0 * x, y, z, 1.0 }, { 2.0 * y, x, z, 1.0 },
        { 2.0 * z, x, y, 1.0 } };
      const double* m = points.Normals + 3 * k;
      for (int axis = 0; axis < 3; ++axis)
      {
        for (int a = 0; a < 4; ++a)
        {
          const double wa = w * slopes[axis][a];
          for (int b = 0; b <= a; ++b)
          {
            lower[columns[axis][a]][columns[axis][b]] += wa * slopes[axis][b];
          }
          rhs[columns[axis][a]] += wa * m[axis];
        }
      }
    });
  Matrix10 valueGram = Matrix10::Zero();
  Matrix10 normal = Matrix10::Zero();
  for (int r = 0; r < 10; ++r)
  {
    for (int c = 0; c <= r; ++c)
    {
      valueGram(r, c) = valueRows[r][c];
      normal(r, c) = valueRows[r][c] + lower[r][c];
    }
  }
  const Eigen::Map<const Vector10> b(rhs);
  if (fit.NumberOfPoints < AlgebraicQuadricMinimumPoints || !normal.allFinite() || !b.allFinite())
  {
    return fit;
  }
  // The eigen-decomposition reads the lower triangle, the one rankUpdate fills.
  const Eigen::SelfAdjointEigenSolver<Matrix10> eigen(normal);
  const Vector10& values = eigen.eigenvalues(); // increasing
  if (eigen.info() != Eigen::Success || !(values[0] > AlgebraicQuadricEigenRatio * values[9]))
  {
    return fit;
  }
  const Vector10 c =
    eigen.eigenvectors() * (eigen.eigenvectors().transpose() * b).cwiseQuotient(values);
  if (!c.allFinite())
  {
    return fit;
  }
  for (int i = 0; i < 10; ++i)
  {
    fit.C[i] = c[i];
  }
  const double squares = c.dot(valueGram.selfadjointView<Eigen::Lower>() * c);
  fit.Residual = radius * std::sqrt(std::max(squares, 0.0) / weights);
  fit.Valid = true;
  return fit;
}

} // namespace pcc

#endif
