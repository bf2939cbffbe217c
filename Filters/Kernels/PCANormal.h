// The PCA normal of a neighbourhood: the eigenvector of the smallest eigenvalue of the covariance
// of the points about their centroid, with a flatness value; and the local sheet of a point, which
// also handles neighbourhoods that span the two sides of a thin part; and the second-order
// refinement of a one-sided normal (QuadricNormal). Header-only, no VTK.
//
// Coordinates are shifted by the first point of the neighbourhood before anything is summed, and
// the covariance is taken about the centroid in a second pass, so a neighbourhood far from the
// origin (coordinates 1e6, spacing 1e-2) gets a normal as accurate as its coordinates allow.
#ifndef pcc_PCANormal_h
#define pcc_PCANormal_h

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace pcc
{

/// Why a neighbourhood has, or has no, normal.
enum class PCANormalStatus : unsigned char
{
  Valid = 0,        ///< a normal was computed
  TooFewPoints = 1, ///< fewer than 3 points
  Coincident = 2,   ///< all points at one place (to rounding)
  Collinear = 3     ///< all points on one line (to rounding): every direction across it fits
};

/// The PCA of one neighbourhood.
struct PCANormalResult
{
  /// Unit normal, signed so that its largest-magnitude component is positive (the first of equal
  /// ones); (0, 0, 0) when Status is not Valid.
  double Normal[3] = { 0.0, 0.0, 0.0 };
  /// Centroid of the points (also set for degenerate neighbourhoods with at least one point).
  double Centroid[3] = { 0.0, 0.0, 0.0 };
  /// Eigenvalues of the covariance (1/count) sum (p - c)(p - c)^T, ascending, clamped at 0.
  double Eigenvalues[3] = { 0.0, 0.0, 0.0 };
  /// 1 - 3 lambda_0 / (lambda_0 + lambda_1 + lambda_2): 1 for points on a plane, 0 for an
  /// isotropic blob (where the "normal" is any direction); 0 when Status is not Valid.
  double Confidence = 0.0;
  PCANormalStatus Status = PCANormalStatus::TooFewPoints;

  bool IsValid() const { return this->Status == PCANormalStatus::Valid; }
};

/// Relative size of the second eigenvalue, lambda_1 / lambda_2, at or below which the points count
/// as collinear: the solver's error on an eigenvalue is about 1e-16 lambda_2, so the plane across
/// the line would be decided by rounding.
constexpr double PCACollinearRatio = 1e-12;

/// Gap between the two sheets of a neighbourhood, in pooled standard deviations of the residuals
/// about each sheet, above which FitSheet() separates them. One Gaussian sheet split at its
/// median gives about 2.7, a uniform spread (a curved sheet) 3.5; two sheets 0.02 apart with noise
/// 0.0014 give 14 along their normal. Measured on 20-nearest-neighbour patches of noisy flat and
/// curved sheets, 99 % of the best cuts (after the refits) stay below 6; two sheets 0.02 apart at
/// the densities of a 2k to 50k point plate scan give 11 to 26 once the axis is found.
constexpr double SheetSeparation = 8.0;

/// The gaps at which FitSheet() goes on: along the start axis, then along the first refitted
/// normal; the fit is kept only if the gap along the second one passes SheetSeparation. Low at
/// first because the PCA axis of two sheets tilts, which blurs them. A single noisy sheet stops
/// half the time at the first and most of the rest at the second; on the two-sheet cases of
/// SheetSeparation, 4 instead of 3 at the second loses 0.1 to 0.8 % of the detections.
constexpr double TentativeSheetSeparation = 3.0;
constexpr double IntermediateSheetSeparation = 4.0;

/// |cosine| between the near plane's normal and the PCA normal above which FitSheet() does not
/// start a second search from it (on the two-sheet patches of SheetSeparation this loses 0.3 % of
/// the detections at most, and it halves the false ones on strongly curved sheets).
constexpr double SameStartCosine = 0.99;

/// lambda_1 / lambda_2 of the pooled covariance below which FitSheet() does not refit (clusters of
/// single or collinear points); far above the closed-form solver's error.
constexpr double RefitDegenerateRatio = 1e-6;

namespace detail
{

// Canonical sign: largest-magnitude component positive.
inline void CanonicalSign(double n[3])
{
  int axis = 0;
  for (int c = 1; c < 3; ++c)
  {
    if (std::abs(n[c]) > std::abs(n[axis]))
    {
      axis = c;
    }
  }
  if (n[axis] < 0.0)
  {
    for (int c = 0; c < 3; ++c)
    {
      n[c] = -n[c];
    }
  }
}

// PCA over `count` points, point(i) returning a pointer to the xyz of the i-th one.
template<typename PointAt>
PCANormalResult PCANormalOf(PointAt point, std::size_t count)
{
  PCANormalResult result;
  if (count == 0)
  {
    return result;
  }
  const double* origin = point(0);
  double magnitude = 0.0;
  double mean[3] = { 0.0, 0.0, 0.0 };
  for (std::size_t i = 0; i < count; ++i)
  {
    const double* p = point(i);
    for (int c = 0; c < 3; ++c)
    {
      mean[c] += p[c] - origin[c];
      magnitude = std::max(magnitude, std::abs(p[c]));
    }
  }
  for (int c = 0; c < 3; ++c)
  {
    mean[c] /= static_cast<double>(count);
    result.Centroid[c] = origin[c] + mean[c];
  }
  if (count < 3)
  {
    return result;
  }
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < count; ++i)
  {
    const double* p = point(i);
    const Eigen::Vector3d d(
      p[0] - origin[0] - mean[0], p[1] - origin[1] - mean[1], p[2] - origin[2] - mean[2]);
    covariance.noalias() += d * d.transpose();
  }
  covariance /= static_cast<double>(count);

  // The iterative solver: the closed form (computeDirect) is 2.7 times faster and its normals are
  // as good (within 6e-14 rad on exact planes), but its small eigenvalues are not: on points of a
  // line it gives lambda_1 / lambda_2 up to 3e-9 (the iterative one 3e-16), so collinear
  // neighbourhoods would pass for thin strips.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  const Eigen::Vector3d lambda = solver.eigenvalues().cwiseMax(0.0);
  for (int c = 0; c < 3; ++c)
  {
    result.Eigenvalues[c] = lambda[c];
  }
  // Rounding of the shifted coordinates is about eps x magnitude; a spread below a few times that
  // is no spread at all.
  const double rounding = 64.0 * std::numeric_limits<double>::epsilon() * magnitude;
  if (std::sqrt(lambda[2]) <= rounding)
  {
    result.Status = PCANormalStatus::Coincident;
    return result;
  }
  if (lambda[1] <= PCACollinearRatio * lambda[2] || std::sqrt(lambda[1]) <= rounding)
  {
    result.Status = PCANormalStatus::Collinear;
    return result;
  }
  const Eigen::Vector3d n = solver.eigenvectors().col(0).normalized();
  for (int c = 0; c < 3; ++c)
  {
    result.Normal[c] = n[c];
  }
  CanonicalSign(result.Normal);
  const double sum = lambda[0] + lambda[1] + lambda[2];
  result.Confidence = std::clamp(1.0 - 3.0 * lambda[0] / sum, 0.0, 1.0);
  result.Status = PCANormalStatus::Valid;
  return result;
}

} // namespace detail

/**
 * PCA normal of the points ids[0 .. count-1] of `xyz` (xyz triples). Index is any integer type.
 */
template<typename Index>
PCANormalResult PCANormal(const double* xyz, const Index* ids, std::size_t count)
{
  return detail::PCANormalOf(
    [&](std::size_t i) { return xyz + 3 * static_cast<std::size_t>(ids[i]); }, count);
}

/**
 * PCA normal of the first `count` points of `xyz`.
 */
inline PCANormalResult PCANormal(const double* xyz, std::size_t count)
{
  return detail::PCANormalOf([&](std::size_t i) { return xyz + 3 * i; }, count);
}

/// The local sheet of a point: see FitSheet().
struct SheetFitResult
{
  /// The normal: the PCA normal, or for a two-sided neighbourhood the refined one (canonical
  /// sign either way).
  double Normal[3] = { 0.0, 0.0, 0.0 };
  /// The query projected along Normal onto its sheet.
  double Projection[3] = { 0.0, 0.0, 0.0 };
  /// The PCA confidence, or for a two-sided neighbourhood that of the pooled within-sheet
  /// covariance.
  double Confidence = 0.0;
  /// True when the neighbourhood was split into two sheets.
  bool TwoSided = false;
  /// Gap between the two clusters in pooled standard deviations: of the two-sided fit, or of the
  /// first cut along the PCA normal.
  double Separation = 0.0;
};

/// Scratch space of FitSheet(), reused between calls to avoid allocations.
using SheetScratch = std::vector<std::pair<double, std::size_t>>;

namespace detail
{

// The best 1-D two-means cut of the residuals in `r` (sorted in place): the contiguous cut with the
// least within-cluster sum of squares. Sets the cluster means and the number of points left of the
// cut; returns whether the gap between the means exceeds `separation` pooled standard deviations
// and the rounding level `rounding`.
inline bool BestCut(SheetScratch& r, double separation, double rounding, double& leftMean,
  double& rightMean, std::size_t& leftCount, double* ratio = nullptr)
{
  const std::size_t count = r.size();
  if (count < 2)
  {
    return false;
  }
  std::sort(r.begin(), r.end());
  // Within-cluster sum of squares of a cut: total - |left| m_l^2 - |right| m_r^2, from prefix sums
  // (the residuals are centred, so nothing large cancels).
  double total = 0.0;
  double squares = 0.0;
  for (const auto& e : r)
  {
    total += e.first;
    squares += e.first * e.first;
  }
  double best = std::numeric_limits<double>::infinity();
  double left = 0.0;
  for (std::size_t cut = 1; cut < count; ++cut)
  {
    left += r[cut - 1].first;
    const double nl = static_cast<double>(cut);
    const double nr = static_cast<double>(count - cut);
    const double ml = left / nl;
    const double mr = (total - left) / nr;
    const double within = squares - nl * ml * ml - nr * mr * mr;
    if (within < best)
    {
      best = within;
      leftMean = ml;
      rightMean = mr;
      leftCount = cut;
    }
  }
  const double pooled = std::sqrt(std::max(best, 0.0) / static_cast<double>(count));
  const double gap = rightMean - leftMean;
  if (ratio)
  {
    *ratio = pooled > 0.0 ? gap / pooled : std::numeric_limits<double>::infinity();
  }
  return gap > separation * pooled && gap > rounding;
}

} // namespace detail

/**
 * The sheet of the neighbourhood ids[0 .. count-1] that `query` lies on. `pca` must be the valid
 * PCA of the same points; `near` (may be nullptr) the PCA of the query and its few nearest points.
 *
 * Usually the neighbourhood is one sheet: the normal is the PCA normal, and the query is projected
 * along it onto the plane through the centroid of `near` (or of the whole neighbourhood without
 * it), which removes most of its noise along the normal. The nearest few points lie on the
 * query's own sheet wherever the sheets are resolved at all, while the centroid of the whole
 * neighbourhood lies between the sheets when it spans two.
 *
 * That case (a part thinner than the neighbourhood is wide: a thin plate, two sheets close
 * together) is looked for explicitly. Its PCA axis tilts, up to a random direction when the
 * neighbourhood is about as wide as the part is thick (the gap adds variance along the normal).
 * So, from the PCA normal and from the normal of `near` in turn: the residuals along the axis are
 * split in two at the best 1-D two-means cut; when the gap between the two means exceeds
 * TentativeSheetSeparation pooled standard deviations, the axis is refitted to the pooled
 * covariance of the two clusters, each about its own mean (two parallel planes), and cut again
 * (gap above IntermediateSheetSeparation: refitted and cut once more). If the last gap exceeds
 * SheetSeparation, the neighbourhood is two-sided: the result has the last refitted normal, and
 * the query is projected onto the plane of the cluster mean nearer to it. The second start is
 * tried only when the first one fails and its axis differs from the PCA normal by more than about
 * 8 degrees (SameStartCosine).
 */
template<typename Index>
SheetFitResult FitSheet(const double* xyz, const Index* ids, std::size_t count,
  const PCANormalResult& pca, const double query[3], SheetScratch& scratch,
  const PCANormalResult* near = nullptr)
{
  SheetFitResult result;
  std::copy_n(pca.Normal, 3, result.Normal);
  result.Confidence = pca.Confidence;
  auto point = [&](std::size_t i) { return xyz + 3 * static_cast<std::size_t>(ids[i]); };
  const double* c = pca.Centroid;
  // On an exact plane the residuals are rounding, and so is any gap between them.
  const double rounding = 64.0 * std::numeric_limits<double>::epsilon() *
    std::max({ std::abs(query[0]), std::abs(query[1]), std::abs(query[2]),
      std::sqrt(pca.Eigenvalues[2]) });

  const bool useNear = near && near->IsValid();
  // Residual about the centroid of the plane the query is projected onto.
  double level = 0.0;
  if (useNear)
  {
    for (int k = 0; k < 3; ++k)
    {
      level += (near->Centroid[k] - c[k]) * pca.Normal[k];
    }
  }
  for (int start = 0; start < (useNear ? 2 : 1) && !result.TwoSided; ++start)
  {
    const double* from = start == 0 ? pca.Normal : near->Normal;
    // Along nearly the same axis the cut would be nearly the same.
    if (start == 1 &&
      std::abs(from[0] * pca.Normal[0] + from[1] * pca.Normal[1] + from[2] * pca.Normal[2]) >
        SameStartCosine)
    {
      break;
    }
    double normal[3] = { from[0], from[1], from[2] };
    double confidence = pca.Confidence;
    constexpr int Refits = 2;
    for (int pass = 0; pass <= Refits; ++pass)
    {
      auto residual = [&](const double* p)
      { return (p[0] - c[0]) * normal[0] + (p[1] - c[1]) * normal[1] + (p[2] - c[2]) * normal[2]; };
      scratch.resize(count);
      for (std::size_t i = 0; i < count; ++i)
      {
        scratch[i] = { residual(point(i)), i };
      }
      double leftMean = 0.0;
      double rightMean = 0.0;
      std::size_t leftCount = 0;
      double separation = 0.0;
      const double threshold = pass == 0 ? TentativeSheetSeparation
        : pass < Refits                  ? IntermediateSheetSeparation
                                         : SheetSeparation;
      const bool cut =
        detail::BestCut(scratch, threshold, rounding, leftMean, rightMean, leftCount, &separation);
      if (start == 0 && pass == 0)
      {
        result.Separation = separation;
      }
      if (!cut)
      {
        break;
      }
      if (pass == Refits)
      {
        const double own = residual(query);
        result.TwoSided = true;
        result.Separation = separation;
        std::copy_n(normal, 3, result.Normal);
        result.Confidence = confidence;
        level = std::abs(own - leftMean) <= std::abs(own - rightMean) ? leftMean : rightMean;
        break;
      }
      // The pooled within-cluster covariance, shifted by the centroid for precision.
      Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
      for (int side = 0; side < 2; ++side)
      {
        const std::size_t first = side == 0 ? 0 : leftCount;
        const std::size_t last = side == 0 ? leftCount : count;
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (std::size_t s = first; s < last; ++s)
        {
          const double* p = point(scratch[s].second);
          mean += Eigen::Vector3d(p[0] - c[0], p[1] - c[1], p[2] - c[2]);
        }
        mean /= static_cast<double>(last - first);
        for (std::size_t s = first; s < last; ++s)
        {
          const double* p = point(scratch[s].second);
          const Eigen::Vector3d d = Eigen::Vector3d(p[0] - c[0], p[1] - c[1], p[2] - c[2]) - mean;
          covariance.noalias() += d * d.transpose();
        }
      }
      // The closed form (see PCANormal for its limits): only a clearly smallest eigenvector is
      // used here.
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
      solver.computeDirect(covariance);
      const Eigen::Vector3d lambda = solver.eigenvalues().cwiseMax(0.0);
      // Clusters of one point each, or of collinear points: nothing to refit to.
      if (!(lambda[1] > RefitDegenerateRatio * lambda[2]))
      {
        break;
      }
      const Eigen::Vector3d refined = solver.eigenvectors().col(0).normalized();
      for (int k = 0; k < 3; ++k)
      {
        normal[k] = refined[k];
      }
      confidence = std::clamp(1.0 - 3.0 * lambda[0] / lambda.sum(), 0.0, 1.0);
    }
  }
  // The projection uses the normal its level was measured along; the sign convention comes after.
  const double own = (query[0] - c[0]) * result.Normal[0] + (query[1] - c[1]) * result.Normal[1] +
    (query[2] - c[2]) * result.Normal[2];
  for (int k = 0; k < 3; ++k)
  {
    result.Projection[k] = query[k] - (own - level) * result.Normal[k];
  }
  detail::CanonicalSign(result.Normal);
  return result;
}

/// Fewest points of QuadricNormal(): the six coefficients of the height quadric and a few more to
/// average the noise over (below that the fit follows the noise).
constexpr std::size_t QuadricMinimumPoints = 10;

/// Smallest pivot of the LDLT of the quadric's normal equations, relative to the largest, at or
/// below which QuadricNormal() gives up: the points do not pin a quadric down (they lie on a line
/// or a conic of the frame's plane, or on too few lines), and its slope would be rounding. The
/// coordinates are scaled to the unit disc, so a well-spread neighbourhood is far above it.
constexpr double QuadricPivotRatio = 1e-9;

/**
 * Second-order refinement of the normal of a one-sided neighbourhood (the normal of a
 * SheetFitResult that is not TwoSided): the gradient at `query` of the height quadric
 * z = c0 + c1 u + c2 v + c3 u^2 + c4 u v + c5 v^2 fitted by least squares to the points
 * ids[0 .. count-1], in the frame (a, b, `normal`) centred at the query and scaled by the largest
 * distance from it to a point. The result, normalize(normal - c1 a - c2 b) with the canonical sign,
 * replaces `normal` (unit on input).
 *
 * Why: the PCA plane is the best plane through the neighbourhood's centroid, so its normal is the
 * surface's normal there, not at the query. Inside a patch the two nearly coincide, but at the open
 * edge of a scanned patch the neighbours all lie on one side and the centroid is a neighbourhood
 * radius inward: on a curved surface the PCA normal leans inward by about the surface's turn over
 * that distance (on the particles of a 25k sphere scan, 7.9 degrees at the edge row, 0.5 inside).
 * The quadric takes the curvature out, and its gradient at the query itself is the normal there.
 * The price is variance: six coefficients from the same points instead of a plane's three.
 *
 * Returns false, leaving `normal` unchanged, for fewer than QuadricMinimumPoints points, points
 * all at the query, or points that do not determine a quadric (QuadricPivotRatio).
 */
template<typename Index>
bool QuadricNormal(
  const double* xyz, const Index* ids, std::size_t count, const double query[3], double normal[3])
{
  if (count < QuadricMinimumPoints)
  {
    return false;
  }
  const Eigen::Vector3d n(normal[0], normal[1], normal[2]);
  // The frame's first axis across the normal's smallest component (never near parallel to it).
  int smallest = 0;
  n.cwiseAbs().minCoeff(&smallest);
  const Eigen::Vector3d a = n.cross(Eigen::Vector3d::Unit(smallest)).normalized();
  const Eigen::Vector3d b = n.cross(a);
  auto offset = [&](std::size_t i)
  {
    const double* p = xyz + 3 * static_cast<std::size_t>(ids[i]);
    return Eigen::Vector3d(p[0] - query[0], p[1] - query[1], p[2] - query[2]);
  };
  double scale = 0.0;
  for (std::size_t i = 0; i < count; ++i)
  {
    scale = std::max(scale, offset(i).norm());
  }
  if (!(scale > 0.0))
  {
    return false;
  }
  // Normal equations of the scaled coordinates (|u|, |v|, |z| <= 1): small and well conditioned
  // wherever the points spread over the disc.
  Eigen::Matrix<double, 6, 6> gram = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> rhs = Eigen::Matrix<double, 6, 1>::Zero();
  for (std::size_t i = 0; i < count; ++i)
  {
    const Eigen::Vector3d q = offset(i) / scale;
    const double u = q.dot(a);
    const double v = q.dot(b);
    Eigen::Matrix<double, 6, 1> phi;
    phi << 1.0, u, v, u * u, u * v, v * v;
    gram.noalias() += phi * phi.transpose();
    rhs.noalias() += phi * q.dot(n);
  }
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(gram);
  const Eigen::Matrix<double, 6, 1> pivots = ldlt.vectorD().cwiseAbs();
  if (ldlt.info() != Eigen::Success || !(pivots.minCoeff() > QuadricPivotRatio * pivots.maxCoeff()))
  {
    return false;
  }
  const Eigen::Matrix<double, 6, 1> c = ldlt.solve(rhs);
  // The slope is the same in scaled and world units (u, v and z share the scale).
  Eigen::Vector3d g = n - c[1] * a - c[2] * b;
  if (!g.allFinite())
  {
    return false;
  }
  g.normalize();
  for (int k = 0; k < 3; ++k)
  {
    normal[k] = g[k];
  }
  detail::CanonicalSign(normal);
  return true;
}

} // namespace pcc

#endif
