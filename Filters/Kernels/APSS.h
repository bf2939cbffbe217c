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

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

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

/// A candidate with positive weight, as a fit's first walk found it: its offset from the query,
/// its weight (confidence included) and its unit normal.
struct WeightedOffset
{
  double Offset[3];
  double Weight;
  const double* Normal;
};
} // namespace detail

/**
 * The oriented points a fit reads, indexed as its candidates: unit normals (xyz triples) and,
 * when given, a confidence per point in (0, 1] that multiplies its weight (nullptr: 1 for all).
 * Only the ratios of the confidences matter: the fits are weighted least squares. Converts from
 * the normals alone.
 */
struct APSSPoints
{
  APSSPoints(const double* normals, const double* confidence = nullptr)
    : Normals(normals)
    , Confidence(confidence)
  {
  }
  /// The confidence of point k.
  double Factor(std::int64_t k) const { return this->Confidence ? this->Confidence[k] : 1.0; }

  const double* Normals;
  const double* Confidence;
};

/**
 * The candidates of `Inner` whose unit normal (Normals + 3 index) faces the way of `Facing` (a
 * positive dot product), for the fits of a point whose normal is Facing. Within the support of a
 * thin part (an ear, a fin, a plate thinner than h) lie the points of its other sheet, with
 * normals the other way; a fit to both sheets puts the surface between them (the ears of the test
 * bed's eared head came out 0.1-0.3 % of D under their surface).
 */
template<typename Candidates>
struct FacingCandidates
{
  Candidates Inner;
  const double* Normals;
  const double* Facing;

  template<typename F>
  void operator()(F&& f) const
  {
    this->Inner(
      [&](std::int64_t k, const double* p)
      {
        const double* m = this->Normals + 3 * k;
        if (m[0] * this->Facing[0] + m[1] * this->Facing[1] + m[2] * this->Facing[2] > 0.0)
        {
          f(k, p);
        }
      });
  }
};

template<typename Candidates>
FacingCandidates<Candidates> Facing(
  Candidates candidates, const APSSPoints& points, const double* facing)
{
  return FacingCandidates<Candidates>{ std::move(candidates), points.Normals, facing };
}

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
 * Kernels/BucketedPoints.h), with the unit normal of candidate `index` at points.Normals +
 * 3 index. Weighted by APSSWeight with support radius h > 0, times the point's confidence:
 * candidates at h or farther get no weight, so a list may hold far points. See the file comment
 * for the formulas, the plane case and the degenerate cases.
 */
template<typename Candidates>
APSSFitResult APSSFit(
  const double q[3], const Candidates& candidates, const APSSPoints& points, double h)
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
      const double w = points.Factor(k) *
        detail::APSSWeightScaled(y[0] * y[0] + y[1] * y[1] + y[2] * y[2], h2, inverseH2);
      if (w > 0.0)
      {
        const double* n = points.Normals + 3 * k;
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
      const double w = points.Factor(k) *
        detail::APSSWeightScaled(y[0] * y[0] + y[1] * y[1] + y[2] * y[2], h2, inverseH2);
      if (w > 0.0)
      {
        const double* n = points.Normals + 3 * k;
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
 * as APSSFit takes them, indices into `points`.
 *
 * Returns true with the projected point in `result` (and the last fit in `lastFit` when given);
 * false when a fit along the way is degenerate or a projection undefined, with `result` = x: a
 * point is never left half-way. iterations = 0 returns x and true without fitting.
 */
template<typename CandidatesAt>
bool APSSProject(const double x[3], const APSSPoints& points, CandidatesAt&& candidatesAt, double h,
  int iterations, double tolerance, double result[3], APSSFitResult* lastFit = nullptr)
{
  double y[3] = { x[0], x[1], x[2] };
  for (int step = 0; step < iterations; ++step)
  {
    const APSSFitResult fit = APSSFit(y, candidatesAt(y), points, h);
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

/// Fewest weighted points of APSSQuadricFit(). Each point gives three equations (its height and
/// the two slopes of its normal), so four already over-determine the six coefficients. The
/// repulsion's fronts advance on the particles with the fewest neighbours (those ahead of the
/// front), so this trades hole fill for accuracy: on the 200k trefoil scan (seed 3, 2 % outliers,
/// every particle on the quadric) 4 / 6 / 8 points give hole fill 85.8 / 73.7 / 69.6 % and
/// outlier residue 0.49 / 0.14 / 0 %; the two-legged shape keeps 100 % fill only with 4 (99.2 %
/// with 6). With the repulsion's anisotropy rule 4 gives residue 0.43 %, 5 gave 0.74 %.
constexpr int APSSQuadricMinimumPoints = 4;

/// A point's normal constrains the quadric's slopes only where it is within 60 degrees of the
/// frame's axis (the mean normal): beyond that the height field's slope -m.a / m.n blows up.
constexpr double APSSQuadricSlopeCosine = 0.5;

/// Smallest LDLT pivot of the quadric's normal equations, relative to the largest, at or below
/// which APSSQuadricFit() gives up (the points do not pin a quadric down: they lie on a line or
/// a conic of the frame's plane). Coordinates are scaled by h, so spread points are far above.
constexpr double APSSQuadricPivotRatio = 1e-9;

/// The result of APSSQuadricFit: the point of the fitted height quadric above or below the query
/// and the quadric's unit normal there, oriented as the input normals.
struct APSSQuadricFitResult
{
  bool Valid = false;
  int NumberOfPoints = 0; ///< points with positive weight
  double Foot[3] = { 0.0, 0.0, 0.0 };
  double Normal[3] = { 0.0, 0.0, 0.0 };
  /// Eigenvalues of the height's Hessian at q (world units, 1 / length; the principal curvatures
  /// where the slope is small), smaller first.
  double Curvatures[2] = { 0.0, 0.0 };

  /// Whether the two curvatures differ by more than `ratio` of the larger and the larger bends
  /// the surface by more than `bend` over the support radius h (|k| h): where a sphere, with one
  /// curvature, does not describe the surface.
  bool IsAnisotropic(double h, double ratio, double bend) const
  {
    const double larger = std::max(std::abs(this->Curvatures[0]), std::abs(this->Curvatures[1]));
    return this->Valid && larger * h > bend &&
      std::abs(this->Curvatures[1] - this->Curvatures[0]) > ratio * larger;
  }
};

/**
 * The anisotropic alternative to APSSFit: the height quadric z = c0 + c1 u + c2 v + c3 u^2 +
 * c4 u v + c5 v^2 in the frame (a, b, n) centred at q, n the weighted mean of the points' unit
 * normals, fitted by weighted least squares (APSSWeight, support h) to the oriented points near
 * q: to each point's height and, like the APSS sphere, to its normal (the slopes dz/du = -m.a /
 * m.n and dz/dv = -m.b / m.n of its normal m, in units of h). Foot = q + c0 n, Normal =
 * normalize(n - c1 a - c2 b). Candidates as for APSSFit.
 *
 * Why: a sphere has one curvature. Where the surface's two principal curvatures differ (a tube
 * of radius r, where the support h is close to r), the fitted sphere takes roughly their mean,
 * and a surface extrapolated along it by h leaves the tube by about (1/r - 1/R) h^2 / 2 (on the
 * 200k trefoil scan, h = 0.8 r: 1 % of D per pass). The quadric keeps both curvatures. Fitted to
 * the heights alone its six coefficients follow the noise where the points lie on one side (a
 * hole's front: on a two-view scan the repulsion's fronts stalled); the normals' slopes pin them
 * down, as the normals do the sphere's. The price is variance where a sphere would do (a sphere-
 * like patch), so the repulsion uses it only where the fit is anisotropic (Kernels/Repulsion.h).
 * Valid is false for fewer than APSSQuadricMinimumPoints weighted points, normals that cancel,
 * or points that do not determine a quadric (APSSQuadricPivotRatio).
 */
template<typename Candidates>
APSSQuadricFitResult APSSQuadricFit(
  const double q[3], const Candidates& candidates, const APSSPoints& points, double h)
{
  APSSQuadricFitResult fit;
  const double h2 = h * h;
  const double inverseH2 = 1.0 / h2;
  Eigen::Vector3d nbar = Eigen::Vector3d::Zero();
  // The weighted points of the first walk, for the second: a third of the candidates of a
  // repulsion's gathered lists have no weight, and the distances and weights were a third of the
  // fit's time. Per thread, reused: the fit runs millions of times a consolidation.
  thread_local std::vector<detail::WeightedOffset> weighted;
  weighted.clear();
  candidates(
    [&](std::int64_t k, const double* p)
    {
      const double y[3] = { p[0] - q[0], p[1] - q[1], p[2] - q[2] };
      const double w = points.Factor(k) *
        detail::APSSWeightScaled(y[0] * y[0] + y[1] * y[1] + y[2] * y[2], h2, inverseH2);
      if (w > 0.0)
      {
        const double* m = points.Normals + 3 * k;
        nbar += w * Eigen::Vector3d(m[0], m[1], m[2]);
        weighted.push_back({ { y[0], y[1], y[2] }, w, m });
      }
    });
  fit.NumberOfPoints = static_cast<int>(weighted.size());
  const double norm = nbar.norm();
  if (fit.NumberOfPoints < APSSQuadricMinimumPoints || !(norm > 0.0) || !std::isfinite(norm))
  {
    return fit;
  }
  const Eigen::Vector3d n = nbar / norm;
  // The frame's first axis across the normal's smallest component (never near parallel to it).
  int smallest = 0;
  n.cwiseAbs().minCoeff(&smallest);
  const Eigen::Vector3d a = n.cross(Eigen::Vector3d::Unit(smallest)).normalized();
  const Eigen::Vector3d b = n.cross(a);
  // The normal equations summed by hand. The height's row is the monomials (1, u, v, u^2, uv,
  // v^2), so its outer product holds only the 15 monomials of degree <= 4 (w u^i v^j in
  // `height`); the slopes' rows (0, 1, 0, 2u, v, 0) and (0, 0, 1, 0, u, 2v) add w times those of
  // degree <= 2 (`slope`). 21 sums a point instead of 33 for the 21 + 12 entries of the lower
  // triangle, and 108 for the three outer products as Eigen expressions.
  double height[15] = {};
  double slope[6] = {};
  double rhs[6] = {};
  // The frame's axes in units of h: |u|, |v| < 1, so the equations stay well conditioned.
  const Eigen::Vector3d as = a / h;
  const Eigen::Vector3d bs = b / h;
  const Eigen::Vector3d ns = n / h;
  for (const detail::WeightedOffset& point : weighted)
  {
    const Eigen::Vector3d y(point.Offset[0], point.Offset[1], point.Offset[2]);
    const double w = point.Weight;
    const double u = y.dot(as);
    const double v = y.dot(bs);
    // w u^i v^j, by degree: 1; u v; uu uv vv; uuu uuv uvv vvv; uuuu uuuv uuvv uvvv vvvv.
    const double wu = w * u, wv = w * v;
    const double wuu = wu * u, wuv = wu * v, wvv = wv * v;
    const double wuuu = wuu * u, wuuv = wuu * v, wuvv = wuv * v, wvvv = wvv * v;
    const double terms[15] = { w, wu, wv, wuu, wuv, wvv, wuuu, wuuv, wuvv, wvvv, wuuu * u, wuuu * v,
      wuuv * v, wuvv * v, wvvv * v };
    for (int t = 0; t < 15; ++t)
    {
      height[t] += terms[t];
    }
    const double z = y.dot(ns);
    for (int t = 0; t < 6; ++t)
    {
      rhs[t] += z * terms[t];
    }
    // The point's normal gives the slopes there: dz/du = -m.a / m.n, dz/dv = -m.b / m.n.
    const double* mk = point.Normal;
    const Eigen::Vector3d m(mk[0], mk[1], mk[2]);
    const double mn = m.dot(n);
    if (mn > APSSQuadricSlopeCosine)
    {
      for (int t = 0; t < 6; ++t)
      {
        slope[t] += terms[t];
      }
      const double ga = -m.dot(a) / mn;
      const double gb = -m.dot(b) / mn;
      rhs[1] += w * ga;
      rhs[2] += w * gb;
      rhs[3] += 2.0 * wu * ga;
      rhs[4] += wv * ga + wu * gb;
      rhs[5] += 2.0 * wv * gb;
    }
  }
  // Height monomials: 0 1, 1 u, 2 v, 3 uu, 4 uv, 5 vv, 6 uuu, 7 uuv, 8 uvv, 9 vvv, 10 uuuu,
  // 11 uuuv, 12 uuvv, 13 uvvv, 14 vvvv; slope monomials 0-5 likewise.
  const double* hm = height;
  const double* sm = slope;
  const double lower[6][6] = {
    { hm[0] },
    { hm[1], hm[3] + sm[0] },
    { hm[2], hm[4], hm[5] + sm[0] },
    { hm[3], hm[6] + 2.0 * sm[1], hm[7], hm[10] + 4.0 * sm[3] },
    { hm[4], hm[7] + sm[2], hm[8] + sm[1], hm[11] + 2.0 * sm[4], hm[12] + sm[3] + sm[5] },
    { hm[5], hm[8], hm[9] + 2.0 * sm[2], hm[12], hm[13] + 2.0 * sm[4], hm[14] + 4.0 * sm[5] },
  };
  Eigen::Matrix<double, 6, 6> gram = Eigen::Matrix<double, 6, 6>::Zero();
  for (int i = 0; i < 6; ++i)
  {
    for (int j = 0; j <= i; ++j)
    {
      gram(i, j) = lower[i][j];
    }
  }
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>, Eigen::Lower> ldlt(gram);
  const Eigen::Matrix<double, 6, 1> pivots = ldlt.vectorD().cwiseAbs();
  if (ldlt.info() != Eigen::Success ||
    !(pivots.minCoeff() > APSSQuadricPivotRatio * pivots.maxCoeff()))
  {
    return fit;
  }
  const Eigen::Matrix<double, 6, 1> c =
    ldlt.solve(Eigen::Map<const Eigen::Matrix<double, 6, 1>>(rhs));
  const Eigen::Vector3d foot = Eigen::Vector3d(q[0], q[1], q[2]) + (h * c[0]) * n;
  const Eigen::Vector3d g = (n - c[1] * a - c[2] * b).normalized();
  if (!foot.allFinite() || !g.allFinite())
  {
    return fit;
  }
  for (int k = 0; k < 3; ++k)
  {
    fit.Foot[k] = foot[k];
    fit.Normal[k] = g[k];
  }
  // Hessian [[2 c3, c4], [c4, 2 c5]] / h in world units.
  const double mean = (c[3] + c[5]) / h;
  const double half = std::hypot(c[3] - c[5], c[4]) / h;
  fit.Curvatures[0] = mean - half;
  fit.Curvatures[1] = mean + half;
  fit.Valid = true;
  return fit;
}

/**
 * Project x onto the surface of APSSQuadricFit by iterating fit and move to the foot, at most
 * `iterations` times (at least once), stopping early once a move is `tolerance` or less (0:
 * always `iterations` moves), as APSSProject. Returns true with the point and the last fit's
 * normal; false, with `result` = x, when a fit along the way is not Valid.
 */
template<typename CandidatesAt>
bool APSSQuadricProject(const double x[3], const APSSPoints& points, CandidatesAt&& candidatesAt,
  double h, int iterations, double tolerance, double result[3], double resultNormal[3],
  APSSQuadricFitResult* lastFit = nullptr)
{
  double y[3] = { x[0], x[1], x[2] };
  for (int step = 0; step < std::max(iterations, 1); ++step)
  {
    const APSSQuadricFitResult fit = APSSQuadricFit(y, candidatesAt(y), points, h);
    if (lastFit)
    {
      *lastFit = fit;
    }
    if (!fit.Valid)
    {
      std::copy_n(x, 3, result);
      return false;
    }
    const double move2 = (fit.Foot[0] - y[0]) * (fit.Foot[0] - y[0]) +
      (fit.Foot[1] - y[1]) * (fit.Foot[1] - y[1]) + (fit.Foot[2] - y[2]) * (fit.Foot[2] - y[2]);
    std::copy_n(fit.Foot, 3, y);
    std::copy_n(fit.Normal, 3, resultNormal);
    if (move2 <= tolerance * tolerance)
    {
      break;
    }
  }
  std::copy_n(y, 3, result);
  return true;
}

} // namespace pcc

#endif
