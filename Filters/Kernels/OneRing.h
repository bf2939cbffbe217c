// The one-ring of an oriented point among candidate neighbours, and the triangles (centre, a, b)
// it spans: the local triangulation that the interpolatory up-sampling of the paper's Section IV-D
// (after Guennebaud, Barthe & Paulin 2005) refines. Header-only, no VTK.
//
// Given a centre c with unit normal n and candidate neighbours q (usually its k nearest points):
// 1. A candidate is dropped when it is farther than MaximumDistance from c, within
//    DuplicateDistance of c, when its normal (if normals are given) makes more than
//    acos(MinimumNormalCosine) with n (the other side of a thin part, or a crease too sharp to
//    interpolate), or when it rises more steeply than MaximumSlope above the tangent plane
//    (|height| > MaximumSlope x tangential distance: it is not beside c but above or below it).
// 2. The rest are projected onto the tangent plane and taken by increasing tangential distance
//    (ties by id). One is rejected when it lies within DuplicateDistance of a neighbour already
//    kept, or behind one: t_q . t_p > |t_p|^2 with t = the tangent-plane offset from c, i.e. q is
//    beyond the line through p perpendicular to c-p. On a regular triangular lattice that keeps
//    the 6 nearest neighbours and rejects every farther point (the next ones, at sqrt(3) and 2
//    spacings, have t_q . t_p = 1.5 and 2 |t_p|^2 against the nearest p in their direction).
// 3. The kept neighbours are ordered by angle about n (counter-clockwise, ties by id), and every
//    consecutive pair (a, b) whose angular gap is at most MaximumGapAngle gives a triangle
//    (c, a, b). A wider gap is a boundary (or a hole) and spans no triangle; MaximumGapAngle is
//    below pi, so two neighbours give at most one triangle.
//
// Every step sorts by a total order on (value, id), so the result depends only on the data, never
// on the order of the candidate list.
#ifndef pcc_OneRing_h
#define pcc_OneRing_h

#include <Eigen/Core>
#include <Eigen/Geometry> // For cross

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace pcc
{

struct OneRingOptions
{
  /// Candidates farther than this from the centre (3D distance) are dropped.
  double MaximumDistance = std::numeric_limits<double>::infinity();
  /// Candidates within this distance of the centre or of a kept neighbour are dropped.
  double DuplicateDistance = 0.0;
  /// Smallest cosine between a neighbour's normal and the centre's (when normals are given).
  double MinimumNormalCosine = 0.5;
  /// Largest |height above the tangent plane| / tangential distance.
  double MaximumSlope = 1.0;
  /// Largest angle between consecutive neighbours that still spans a triangle, in (0, pi).
  double MaximumGapAngle = 2.0 * 3.14159265358979323846 / 3.0;
};

/// Scratch space of OneRing, reusable across calls (one per thread).
template<typename Index>
struct OneRingWorkspace
{
  struct Neighbor
  {
    Index Id;
    double Distance; // in the tangent plane
    double Angle;    // in (-pi, pi]
    double T[2];     // tangent-plane offset from the centre
  };
  std::vector<Neighbor> Candidates;
  std::vector<Neighbor> Ring;
};

/**
 * The one-ring of the centre c (unit normal n) among the `count` candidates `neighbors` (ids into
 * the xyz triples `coordinates`; `normals`, unit xyz triples for the same ids, may be null to skip
 * the normal test). The centre itself may be among the candidates: it is dropped as a duplicate.
 * Appends to `triangles` the pairs (a, b) of neighbour ids, counter-clockwise about n, of the
 * triangles (c, a, b), and returns the number of ring neighbours kept.
 */
template<typename Index>
std::size_t OneRing(const double c[3], const double n[3], const double* coordinates,
  const double* normals, const Index* neighbors, std::size_t count, const OneRingOptions& options,
  OneRingWorkspace<Index>& workspace, std::vector<std::pair<Index, Index>>& triangles)
{
  using Neighbor = typename OneRingWorkspace<Index>::Neighbor;
  const Eigen::Vector3d centre(c[0], c[1], c[2]);
  const Eigen::Vector3d normal(n[0], n[1], n[2]);
  // A tangent frame: u perpendicular to n, built from the axis least aligned with n.
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  Eigen::Index smallest = 0;
  normal.cwiseAbs().minCoeff(&smallest);
  axis[smallest] = 1.0;
  const Eigen::Vector3d u = normal.cross(axis).normalized();
  const Eigen::Vector3d v = normal.cross(u);

  const double maximumDistance2 = options.MaximumDistance * options.MaximumDistance;
  const double duplicate2 = options.DuplicateDistance * options.DuplicateDistance;
  auto& candidates = workspace.Candidates;
  candidates.clear();
  for (std::size_t k = 0; k < count; ++k)
  {
    const Index id = neighbors[k];
    const double* q = coordinates + 3 * id;
    const Eigen::Vector3d d(q[0] - c[0], q[1] - c[1], q[2] - c[2]);
    const double distance2 = d.squaredNorm();
    if (distance2 > maximumDistance2 || distance2 <= duplicate2)
    {
      continue;
    }
    if (normals)
    {
      const double* m = normals + 3 * id;
      if (m[0] * n[0] + m[1] * n[1] + m[2] * n[2] < options.MinimumNormalCosine)
      {
        continue;
      }
    }
    const double t0 = d.dot(u);
    const double t1 = d.dot(v);
    const double tangential = std::sqrt(t0 * t0 + t1 * t1);
    if (std::abs(d.dot(normal)) > options.MaximumSlope * tangential)
    {
      continue;
    }
    candidates.push_back(Neighbor{ id, tangential, std::atan2(t1, t0), { t0, t1 } });
  }
  std::sort(candidates.begin(), candidates.end(),
    [](const Neighbor& a, const Neighbor& b)
    { return a.Distance < b.Distance || (a.Distance == b.Distance && a.Id < b.Id); });

  auto& ring = workspace.Ring;
  ring.clear();
  for (const Neighbor& q : candidates)
  {
    bool keep = true;
    for (const Neighbor& p : ring)
    {
      const double dx = q.T[0] - p.T[0];
      const double dy = q.T[1] - p.T[1];
      const double along = q.T[0] * p.T[0] + q.T[1] * p.T[1];
      if (dx * dx + dy * dy <= duplicate2 || along > p.Distance * p.Distance)
      {
        keep = false;
        break;
      }
    }
    if (keep)
    {
      ring.push_back(q);
    }
  }
  std::sort(ring.begin(), ring.end(),
    [](const Neighbor& a, const Neighbor& b)
    { return a.Angle < b.Angle || (a.Angle == b.Angle && a.Id < b.Id); });

  const std::size_t m = ring.size();
  if (m >= 2)
  {
    constexpr double twoPi = 2.0 * 3.14159265358979323846;
    for (std::size_t i = 0; i < m; ++i)
    {
      const Neighbor& a = ring[i];
      const Neighbor& b = ring[(i + 1) % m];
      const double gap = i + 1 < m ? b.Angle - a.Angle : b.Angle + twoPi - a.Angle;
      if (gap > 0.0 && gap <= options.MaximumGapAngle)
      {
        triangles.emplace_back(a.Id, b.Id);
      }
    }
  }
  return m;
}

} // namespace pcc

#endif
