// Algebraic point set surfaces (APSS; Guennebaud & Gross 2007): the weighted fit of an algebraic
// sphere to oriented points in closed form, and the projection of a point onto the surface it
// defines. The paper's Appendix II (cut in our copy) uses it for the repulsion operator.
// Header-only, no VTK.
//
// The sphere is the zero set of s(x) = u_c + u_l . y + u_q |y|^2 with y = x - q, i.e. in
// coordinates centred at the query point q: the sums then involve lengths of the order of the
// support radius only, so a neighbourhood far from the origin (survey coordinates near 1e6) loses
// nothing to cancellation. With weights w_i of the points p_i (y_i = p_i - q) and their unit
// normals n_i, W = sum w_i, ybar = sum w_i y_i / W, nbar = sum w_i n_i / W, the closed form for
// oriented points (G&G's eq. with the gradient constraint grad s(p_i) = n_i) is
//   u_q = 1/2 [sum w_i (y_i - ybar) . n_i] / [sum w_i |y_i - ybar|^2]
//   u_l = nbar - 2 u_q ybar
//   u_c = -(u_l . ybar + u_q sum w_i |y_i|^2 / W).
// The sums are taken about the weighted centroid (two passes), which equals the one-pass form
// (sum w p.n - (sum w p).(sum w n)/W and so on) without its cancellation. On exact points of a
// sphere of radius R with outward normals this gives u_q = 1/(2R) and the sphere itself, whatever
// the weights; with inward normals u_q = -1/(2R).
// - Sphere: centre c = -u_l / (2 u_q), radius sqrt(|c|^2 - u_c / u_q), signed like u_q (> 0: the
//   normals point away from the centre).
// - Plane, when |u_q| L < APSSPlaneTolerance with L the weighted RMS distance of the points from
//   their centroid (u_q L is the sagitta of the sphere over the neighbourhood relative to L): the
//   plane through ybar with normal nbar / |nbar|. At the threshold the plane departs from the
//   sphere by 1e-8 L and the sphere's centre lies 5e7 L away, where a projection loses about
//   2.2e-16 x 5e7 L ~ 1e-8 L to rounding: the two errors balance there.
// - Degenerate, never NaN: fewer than APSSMinimumPoints points with positive weight, all points
//   within 1e-9 h of one another (coincident), all within 1e-6 of their extent of a line
//   (collinear: the surface across the line is not determined), normals that cancel (|nbar| <
//   1e-6 in the plane case), a sphere without real points (|c|^2 - u_c/u_q <= 0), or anything not
//   finite (a NaN in the input).
//
// Weights: w = (1 - r^2/h^2)^4 for r < h, 0 beyond (G&G's choice). It reaches 0 with three
// vanishing derivatives, so the fitted sphere, and the surface, change smoothly as the query
// moves (the projection iterates converge); and it stays broad (0.32 at h/2), so with h = 2 Lavg a
// fit averages the some 40 particles within h. WLOP's theta = exp(-16 r^2/h^2) is 0.018 at h/2: a
// fit with it would rest on the query particle and its few nearest neighbours, and amplify their
// noise.
//
// Sums run in the order of the candidate list (an id list or a bucket walk, as the WLOP kernels
// take them), so a result depends only on the data and that order, never on threads.
#ifndef pcc_APSS_h
#define pcc_APSS_h

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace pcc
{

/// A fit needs at least this many points with positive weight.
constexpr int APSSMinimumPoints = 3;

/// Plane when |u_q| x (RMS spread of the points) is below this (see the file comment).
constexpr double APSSPlaneTolerance = 1e-8;

/// Points all within this fraction of h of their centroid (RMS) count as coincident.
constexpr double APSSCoincidentTolerance = 1e-9;

/// Points whose RMS spread across their main axis is below this fraction of the spread along it
/// count as collinear.
constexpr double APSSCollinearTolerance = 1e-6;

/// A plane fit whose mean normal is shorter than this has normals that cancel (no orientation).
constexpr double APSSCancellingNormalsTolerance = 1e-6;

/// The weight of a point at squared distance r2 from the query, support radius h (h2 = h^2).
inline double APSSWeight(double r2, double h2)
{
  if (r2 >= h2)
  {
    return 0.0;
  }
  const double t = 1.0 - r2 / h2;
  const double t2 = t * t;
  return t2 * t2;
}

namespace detail
{
/// APSSWeight with the reciprocal 1 / h^2 precomputed (a product instead of a division in the
/// fits' inner loops; equal to APSSWeight to rounding).
inline double APSSWeightScaled(double r2, double h2, double inverseH2)
{
  if (!(r2 < h2))
  {
    return 0.0;
  }
  const double t = std::max(1.0 - r2 * inverseH2, 0.0);
  const double t2 = t * t;
  return t2 * t2;
}
} // namespace detail

/// What a fit found.
enum class APSSShape
{
  Sphere,
  Plane,
  Degenerate
};

/// Why a fit is degenerate (None for a sphere or a plane).
enum class APSSDegeneracy
{
  None,
  TooFewPoints,
  Coincident,
  Collinear,
  CancellingNormals,
  ImaginarySphere,
  NotFinite
};

/**
 * The result of APSSFit: the algebraic sphere s(x) = Uc + Ul . (x - Origin) + Uq |x - Origin|^2
 * (for a plane Uq = 0, |Ul| = 1 and s is the signed distance; for a sphere s is close to the
 * signed distance near the surface), with its geometric form: Center and the signed Radius for a
 * sphere, Point and the unit Normal for a plane. The sign convention follows the input normals:
 * the gradient of s, and so Normal(), points the way they do. A degenerate fit has Uc = Uq = 0,
 * Ul = 0 and answers false to every query.
 */
struct APSSFitResult
{
  APSSShape Shape = APSSShape::Degenerate;
  APSSDegeneracy Degeneracy = APSSDegeneracy::TooFewPoints;
  int NumberOfPoints = 0; ///< points with positive weight

  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Uc = 0.0;
  double Ul[3] = { 0.0, 0.0, 0.0 };
  double Uq = 0.0;

  double Center[3] = { 0.0, 0.0, 0.0 }; ///< sphere: world coordinates
  double Radius = 0.0;                  ///< sphere: > 0 when the normals point away from Center
  double Point[3] = { 0.0, 0.0, 0.0 };  ///< plane: a point on it (the weighted centroid)
  double Normal[3] = { 0.0, 0.0, 0.0 }; ///< plane: unit normal

  bool IsValid() const { return this->Shape != APSSShape::Degenerate; }

  /// s(x); 0 for a degenerate fit.
  double Value(const double x[3]) const
  {
    const double y[3] = { x[0] - this->Origin[0], x[1] - this->Origin[1], x[2] - this->Origin[2] };
    return this->Uc + this->Ul[0] * y[0] + this->Ul[1] * y[1] + this->Ul[2] * y[2] +
      this->Uq * (y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
  }

  /// The unit gradient of s at x (the surface normal there, oriented as the input normals).
  /// False (and `normal` untouched) for a degenerate fit or where the gradient vanishes (the
  /// sphere's centre).
  bool GetNormal(const double x[3], double normal[3]) const
  {
    if (!this->IsValid())
    {
      return false;
    }
    double g[3];
    for (int c = 0; c < 3; ++c)
    {
      g[c] = this->Ul[c] + 2.0 * this->Uq * (x[c] - this->Origin[c]);
    }
    const double norm = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    if (!(norm > 0.0) || !std::isfinite(norm))
    {
      return false;
    }
    for (int c = 0; c < 3; ++c)
    {
      normal[c] = g[c] / norm;
    }
    return true;
  }

  /// The closest point of the sphere or plane to x. False (and `result` untouched) for a
  /// degenerate fit or x at the sphere's centre (every point of the sphere is closest).
  bool Project(const double x[3], double result[3]) const
  {
    // In the fit's local coordinates: differences of nearby points stay exact.
    double y[3];
    for (int c = 0; c < 3; ++c)
    {
      y[c] = x[c] - this->Origin[c];
    }
    if (this->Shape == APSSShape::Plane)
    {
      const double s = this->Uc + this->Ul[0] * y[0] + this->Ul[1] * y[1] + this->Ul[2] * y[2];
      for (int c = 0; c < 3; ++c)
      {
        result[c] = this->Origin[c] + (y[c] - s * this->Ul[c]);
      }
      return true;
    }
    if (this->Shape != APSSShape::Sphere)
    {
      return false;
    }
    double v[3];
    for (int c = 0; c < 3; ++c)
    {
      v[c] = y[c] - (this->Center[c] - this->Origin[c]);
    }
    const double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (!(norm > 0.0))
    {
      return false;
    }
    const double scale = std::abs(this->Radius) / norm;
    for (int c = 0; c < 3; ++c)
    {
      result[c] = this->Center[c] + scale * v[c];
    }
    return true;
  }
};

namespace detail
{
inline APSSFitResult DegenerateFit(APSSDegeneracy why, int numberOfPoints, const double q[3])
{
  APSSFitResult fit;
  fit.Degeneracy = why;
  fit.NumberOfPoints = numberOfPoints;
  for (int c = 0; c < 3; ++c)
  {
    fit.Origin[c] = q[c];
  }
  return fit;
}
} // namespace detail

/**
 * Fit the algebraic sphere at query point q to the oriented points that `candidates` lists: a
 * callable `candidates(f)` calling f(index, xyz pointer) once per candidate in a fixed order (as
 * the WLOP kernels take them: pcc::Neighbors over an id list, or a bucket walk of
 * Kernels/BucketedPoints.h), with the unit normal of candidate `index` at normals + 3 index.
 * Weighted by APSSWeight with support radius h > 0: candidates at h or farther get no weight, so
 * a list may hold far points. See the file comment for the formulas, the plane case and the
 * degenerate cases.
 */
template<typename Candidates>
APSSFitResult APSSFit(
  const double q[3], const Candidates& candidates, const double* normals, double h)
{
  const double h2 = h * h;
  const double inverseH2 = 1.0 / h2;

  // Pass 1: total weight, weighted centroid and mean normal (local coordinates).
  double weight = 0.0;
  double ybar[3] = { 0.0, 0.0, 0.0 };
  double nbar[3] = { 0.0, 0.0, 0.0 };
  int used = 0;
  candidates(
    [&](std::int64_t k, const double* p)
    {
      const double y[3] = { p[0] - q[0], p[1] - q[1], p[2] - q[2] };
      const double w =
        detail::APSSWeightScaled(y[0] * y[0] + y[1] * y[1] + y[2] * y[2], h2, inverseH2);
      if (w > 0.0)
      {
        const double* n = normals + 3 * k;
        ++used;
        weight += w;
        for (int c = 0; c < 3; ++c)
        {
          ybar[c] += w * y[c];
          nbar[c] += w * n[c];
        }
      }
    });
  if (used < APSSMinimumPoints)
  {
    return detail::DegenerateFit(APSSDegeneracy::TooFewPoints, used, q);
  }
  for (int c = 0; c < 3; ++c)
  {
    ybar[c] /= weight;
    nbar[c] /= weight;
  }

  // Pass 2: the weighted covariance about the centroid and the normal-position correlation.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  double correlation = 0.0;
  candidates(
    [&](std::int64_t k, const double* p)
    {
      const double y[3] = { p[0] - q[0], p[1] - q[1], p[2] - q[2] };
      const double w =
        detail::APSSWeightScaled(y[0] * y[0] + y[1] * y[1] + y[2] * y[2], h2, inverseH2);
      if (w > 0.0)
      {
        const double* n = normals + 3 * k;
        const double d[3] = { y[0] - ybar[0], y[1] - ybar[1], y[2] - ybar[2] };
        // The lower triangle only: the eigen solver reads no more.
        for (int a = 0; a < 3; ++a)
        {
          const double wd = w * d[a];
          for (int b = 0; b <= a; ++b)
          {
            covariance(a, b) += wd * d[b];
          }
        }
        correlation += w * (d[0] * n[0] + d[1] * n[1] + d[2] * n[2]);
      }
    });
  covariance /= weight;
  correlation /= weight;
  const double variance = covariance.trace(); // sum w |y - ybar|^2 / W
  if (!std::isfinite(variance) || !std::isfinite(correlation) ||
    !std::isfinite(nbar[0] + nbar[1] + nbar[2]))
  {
    return detail::DegenerateFit(APSSDegeneracy::NotFinite, used, q);
  }
  if (!(variance > APSSCoincidentTolerance * APSSCoincidentTolerance * h2))
  {
    return detail::DegenerateFit(APSSDegeneracy::Coincident, used, q);
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
  eigen.computeDirect(covariance, Eigen::EigenvaluesOnly);
  // Ascending: the middle one is the spread across the main axis.
  const Eigen::Vector3d lambda = eigen.eigenvalues();
  if (!(lambda[1] > APSSCollinearTolerance * APSSCollinearTolerance * lambda[2]))
  {
    return detail::DegenerateFit(APSSDegeneracy::Collinear, used, q);
  }

  APSSFitResult fit;
  fit.NumberOfPoints = used;
  for (int c = 0; c < 3; ++c)
  {
    fit.Origin[c] = q[c];
  }
  const double uq = 0.5 * correlation / variance;
  const double spread = std::sqrt(variance);
  if (std::abs(uq) * spread < APSSPlaneTolerance)
  {
    const double norm = std::sqrt(nbar[0] * nbar[0] + nbar[1] * nbar[1] + nbar[2] * nbar[2]);
    if (!(norm >= APSSCancellingNormalsTolerance))
    {
      return detail::DegenerateFit(APSSDegeneracy::CancellingNormals, used, q);
    }
    fit.Shape = APSSShape::Plane;
    fit.Degeneracy = APSSDegeneracy::None;
    fit.Uq = 0.0;
    fit.Uc = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      fit.Ul[c] = nbar[c] / norm;
      fit.Uc -= fit.Ul[c] * ybar[c];
      fit.Normal[c] = fit.Ul[c];
      fit.Point[c] = q[c] + ybar[c];
    }
    return fit;
  }

  // sum w |y|^2 / W = variance + |ybar|^2.
  const double meanSquare = variance + (ybar[0] * ybar[0] + ybar[1] * ybar[1] + ybar[2] * ybar[2]);
  double ul[3];
  double center[3];
  double ulDotYbar = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    ul[c] = nbar[c] - 2.0 * uq * ybar[c];
    ulDotYbar += ul[c] * ybar[c];
    center[c] = -ul[c] / (2.0 * uq);
  }
  const double uc = -(ulDotYbar + uq * meanSquare);
  const double radius2 =
    center[0] * center[0] + center[1] * center[1] + center[2] * center[2] - uc / uq;
  if (!(radius2 > 0.0))
  {
    return detail::DegenerateFit(
      std::isfinite(radius2) ? APSSDegeneracy::ImaginarySphere : APSSDegeneracy::NotFinite, used,
      q);
  }
  fit.Shape = APSSShape::Sphere;
  fit.Degeneracy = APSSDegeneracy::None;
  fit.Uq = uq;
  fit.Uc = uc;
  const double radius = std::sqrt(radius2);
  fit.Radius = uq > 0.0 ? radius : -radius;
  for (int c = 0; c < 3; ++c)
  {
    fit.Ul[c] = ul[c];
    fit.Center[c] = q[c] + center[c];
  }
  if (!std::isfinite(fit.Radius) || !std::isfinite(fit.Center[0] + fit.Center[1] + fit.Center[2]))
  {
    return detail::DegenerateFit(APSSDegeneracy::NotFinite, used, q);
  }
  return fit;
}

/**
 * Project x onto the APSS of oriented points by iterating fit and project: fit at the current
 * position, move to the closest point of the fitted sphere or plane, at most `iterations` times,
 * stopping early once a step moves by `tolerance` or less (0: always `iterations` steps).
 * `candidatesAt(const double y[3])` returns the candidates near y (at least those closer than h)
 * as APSSFit takes them, indices into the unit `normals`.
 *
 * Returns true with the projected point in `result` (and the last fit in `lastFit` when given);
 * false when a fit along the way is degenerate or a projection undefined, with `result` = x: a
 * point is never left half-way. iterations = 0 returns x and true without fitting.
 */
template<typename CandidatesAt>
bool APSSProject(const double x[3], const double* normals, CandidatesAt&& candidatesAt, double h,
  int iterations, double tolerance, double result[3], APSSFitResult* lastFit = nullptr)
{
  double y[3] = { x[0], x[1], x[2] };
  for (int step = 0; step < iterations; ++step)
  {
    const APSSFitResult fit = APSSFit(y, candidatesAt(y), normals, h);
    double z[3];
    if (!fit.Project(y, z))
    {
      for (int c = 0; c < 3; ++c)
      {
        result[c] = x[c];
      }
      if (lastFit)
      {
        *lastFit = fit;
      }
      return false;
    }
    const double move2 =
      (z[0] - y[0]) * (z[0] - y[0]) + (z[1] - y[1]) * (z[1] - y[1]) + (z[2] - y[2]) * (z[2] - y[2]);
    for (int c = 0; c < 3; ++c)
    {
      y[c] = z[c];
    }
    if (lastFit)
    {
      *lastFit = fit;
    }
    if (move2 <= tolerance * tolerance)
    {
      break;
    }
  }
  for (int c = 0; c < 3; ++c)
  {
    result[c] = y[c];
  }
  return true;
}

} // namespace pcc

#endif
