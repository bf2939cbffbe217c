// The mean-shift outlier test of the paper's Section IV-B (its listing is cut; the reading and
// the measurements behind it are in docs/ALGORITHM.md). Header-only, no VTK.
//
// Each point x_i is moved b times, all points together (Jacobi: step t reads only the positions
// of step t - 1), to the mean of the current positions of its neighbours N(i). The neighbour sets
// are found once, on the original points, and the point itself is not among them. Then, with
// Delta_i = x_i^b - x_i^0:
// - d_i = |Delta_i - mean_{j in N(i)} Delta_j|, the shift of x_i relative to the shift of its
//   neighbourhood. On a curved or bounded patch every point drifts the same way (inwards, away
//   from the edge) by about as much as an outlier near the surface moves; that common drift is
//   what the raw shift |Delta_i| mostly measures, so it cannot tell the two apart.
// - dbar_i = the median of d_j over j in N(i): the typical relative shift around x_i, computed
//   locally so that it adapts to the spacing (the paper's remark).
// - z_i = the distance of x_i from the least-squares plane of its neighbours (their centroid and
//   smallest principal axis; x_i itself is not in the fit), and zbar_i = 1.4826 x the median of
//   z_j over j in N(i): the robust standard deviation of the heights around x_i (for Gaussian
//   heights the median of |z| is 0.674 sigma), but at least a twentieth of x_i's mean neighbour
//   distance: on exactly flat or regular data the heights are rounding noise and their median
//   no scale (a smooth surface's own sagitta over the neighbourhood is of that order, and the
//   stray particles this is for stand 0.3 - 0.9 spacings off).
// - x_i is an outlier when d_i > s dbar_i, or when it is isolated: its mean distance to its
//   neighbours exceeds s times the median of that distance over all points (a cluster of stray
//   points far from the surface shifts as a whole and has large dbar, but is sparse), or when it
//   stands off its neighbours' plane: z_i > s zbar_i. The last catches what the shift misses
//   where the particles are coarse: WLOP leaves a drawn outlier particle a fraction of the
//   spacing above the surface (the attraction pulls it down, the particles below push it up),
//   and there it moves no farther than the surface's own drift (measured in
//   TestMeanShiftOutlierRemoval).
// Strict comparisons keep points whose figures are all 0 (coincident neighbours) inliers.
//
// The functions work on ranges [begin, end) of point indices and write only the entries of their
// range, so a caller may run them in parallel; sums run in neighbour order, so a result depends
// only on the data, never on threads.
#ifndef pcc_MeanShift_h
#define pcc_MeanShift_h

#include "Statistics.h"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace pcc
{

/// Neighbour lists in compressed rows: the neighbours of point i are
/// Ids[Offsets[i]] ... Ids[Offsets[i + 1] - 1]; Offsets has one entry more than there are points.
struct NeighborLists
{
  std::vector<std::int64_t> Offsets{ 0 };
  std::vector<std::int64_t> Ids;

  std::int64_t GetNumberOfPoints() const
  {
    return static_cast<std::int64_t>(this->Offsets.size()) - 1;
  }
};

/**
 * One Jacobi mean-shift step for the points [begin, end): out[i] = the mean of in[j] over the
 * neighbours j of i (xyz triples). A point without neighbours stays where it is. `in` and `out`
 * must not overlap.
 */
inline void MeanShiftStep(const double* in, const NeighborLists& neighbors, double* out,
  std::int64_t begin, std::int64_t end)
{
  for (std::int64_t i = begin; i < end; ++i)
  {
    const std::int64_t first = neighbors.Offsets[i];
    const std::int64_t last = neighbors.Offsets[i + 1];
    if (first == last)
    {
      for (int c = 0; c < 3; ++c)
      {
        out[3 * i + c] = in[3 * i + c];
      }
      continue;
    }
    double sum[3] = { 0.0, 0.0, 0.0 };
    for (std::int64_t n = first; n < last; ++n)
    {
      const double* p = in + 3 * neighbors.Ids[n];
      for (int c = 0; c < 3; ++c)
      {
        sum[c] += p[c];
      }
    }
    const double count = static_cast<double>(last - first);
    for (int c = 0; c < 3; ++c)
    {
      out[3 * i + c] = sum[c] / count;
    }
  }
}

/// Robust standard deviation from the median of absolute values: sigma = 1.4826 median |z|.
constexpr double MedianToSigma = 1.4826;

/// The floor of zbar_i as a fraction of the mean neighbour distance (see the file comment).
constexpr double HeightScaleFloor = 0.05;

/**
 * z_i of the file comment for point i: the distance of original[i] from the least-squares plane
 * of its neighbours' original positions. 0 with fewer than 3 neighbours or when they all
 * coincide; sums about the neighbours' first point (lengths of the order of the spacing only).
 */
inline double MeanShiftHeight(
  const double* original, const NeighborLists& neighbors, std::int64_t i)
{
  const std::int64_t first = neighbors.Offsets[i];
  const std::int64_t last = neighbors.Offsets[i + 1];
  if (last - first < 3)
  {
    return 0.0;
  }
  const double* origin = original + 3 * neighbors.Ids[first];
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (std::int64_t n = first; n < last; ++n)
  {
    const double* p = original + 3 * neighbors.Ids[n];
    centroid += Eigen::Vector3d(p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]);
  }
  const double count = static_cast<double>(last - first);
  centroid /= count;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::int64_t n = first; n < last; ++n)
  {
    const double* p = original + 3 * neighbors.Ids[n];
    const Eigen::Vector3d e =
      Eigen::Vector3d(p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]) - centroid;
    covariance += e * e.transpose();
  }
  if (covariance.trace() == 0.0)
  {
    return 0.0;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance / count);
  const double* x = original + 3 * i;
  const Eigen::Vector3d offset =
    Eigen::Vector3d(x[0] - origin[0], x[1] - origin[1], x[2] - origin[2]) - centroid;
  return std::abs(offset.dot(eigen.eigenvectors().col(0)));
}

/**
 * For the points [begin, end): relativeShift[i] = d_i (see the file comment) from the original
 * and shifted positions, neighborDistance[i] = the mean distance of x_i^0 to its neighbours
 * (0 without neighbours) and height[i] = z_i (MeanShiftHeight).
 */
inline void MeanShiftRelativeShifts(const double* original, const double* shifted,
  const NeighborLists& neighbors, std::int64_t begin, std::int64_t end, double* relativeShift,
  double* neighborDistance, double* height)
{
  for (std::int64_t i = begin; i < end; ++i)
  {
    const std::int64_t first = neighbors.Offsets[i];
    const std::int64_t last = neighbors.Offsets[i + 1];
    double delta[3];
    for (int c = 0; c < 3; ++c)
    {
      delta[c] = shifted[3 * i + c] - original[3 * i + c];
    }
    double meanDelta[3] = { 0.0, 0.0, 0.0 };
    double distance = 0.0;
    for (std::int64_t n = first; n < last; ++n)
    {
      const std::int64_t j = neighbors.Ids[n];
      double d2 = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        meanDelta[c] += shifted[3 * j + c] - original[3 * j + c];
        const double e = original[3 * j + c] - original[3 * i + c];
        d2 += e * e;
      }
      distance += std::sqrt(d2);
    }
    const double count = static_cast<double>(std::max<std::int64_t>(last - first, 1));
    double d2 = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      const double e = delta[c] - (last > first ? meanDelta[c] / count : delta[c]);
      d2 += e * e;
    }
    relativeShift[i] = std::sqrt(d2);
    neighborDistance[i] = distance / count;
    height[i] = MeanShiftHeight(original, neighbors, i);
  }
}

/**
 * The outlier test for the points [begin, end), from MeanShiftRelativeShifts' figures and the
 * median of neighborDistance over all points: spacing[i] = dbar_i, heightScale[i] = zbar_i,
 * isOutlier[i] as in the file comment with s = `threshold`.
 */
inline void MeanShiftClassify(const double* relativeShift, const double* neighborDistance,
  const double* height, double medianNeighborDistance, const NeighborLists& neighbors,
  double threshold, std::int64_t begin, std::int64_t end, unsigned char* isOutlier, double* spacing,
  double* heightScale)
{
  std::vector<double> scratch;
  for (std::int64_t i = begin; i < end; ++i)
  {
    const std::int64_t first = neighbors.Offsets[i];
    const std::int64_t last = neighbors.Offsets[i + 1];
    scratch.clear();
    for (std::int64_t n = first; n < last; ++n)
    {
      scratch.push_back(relativeShift[neighbors.Ids[n]]);
    }
    spacing[i] = scratch.empty() ? 0.0 : PercentileInPlace(scratch, 50.0);
    scratch.clear();
    for (std::int64_t n = first; n < last; ++n)
    {
      scratch.push_back(height[neighbors.Ids[n]]);
    }
    heightScale[i] =
      std::max(scratch.empty() ? 0.0 : MedianToSigma * PercentileInPlace(scratch, 50.0),
        HeightScaleFloor * neighborDistance[i]);
    isOutlier[i] = relativeShift[i] > threshold * spacing[i] ||
        neighborDistance[i] > threshold * medianNeighborDistance ||
        height[i] > threshold * heightScale[i]
      ? 1
      : 0;
  }
}

/// What MeanShiftOutliers returns, one entry per point.
struct MeanShiftResult
{
  std::vector<unsigned char> IsOutlier;
  std::vector<double> Shift;            ///< d_i
  std::vector<double> Spacing;          ///< dbar_i
  std::vector<double> NeighborDistance; ///< mean distance to the neighbours
  std::vector<double> Height;           ///< z_i
  std::vector<double> HeightScale;      ///< zbar_i
};

/**
 * The whole test on one thread: `xyz` holds the points (x, y, z triples), `neighbors` their
 * neighbour lists, `numberOfShifts` is b (0 leaves every point in place) and `threshold` is s.
 * The filter runs the same steps in parallel.
 */
inline MeanShiftResult MeanShiftOutliers(const std::vector<double>& xyz,
  const NeighborLists& neighbors, int numberOfShifts, double threshold)
{
  const std::int64_t n = neighbors.GetNumberOfPoints();
  std::vector<double> current = xyz;
  std::vector<double> next(xyz.size());
  for (int step = 0; step < numberOfShifts; ++step)
  {
    MeanShiftStep(current.data(), neighbors, next.data(), 0, n);
    current.swap(next);
  }
  MeanShiftResult result;
  result.IsOutlier.resize(n);
  result.Shift.resize(n);
  result.Spacing.resize(n);
  result.NeighborDistance.resize(n);
  result.Height.resize(n);
  result.HeightScale.resize(n);
  MeanShiftRelativeShifts(xyz.data(), current.data(), neighbors, 0, n, result.Shift.data(),
    result.NeighborDistance.data(), result.Height.data());
  MeanShiftClassify(result.Shift.data(), result.NeighborDistance.data(), result.Height.data(),
    Median(result.NeighborDistance), neighbors, threshold, 0, n, result.IsOutlier.data(),
    result.Spacing.data(), result.HeightScale.data());
  return result;
}

} // namespace pcc

#endif
