// Whether data lie all around a point on its tangent plane: the test by which the composite tells
// growth that fills a hole bounded by data from growth that runs into the open
// (vtkIterativeConsolidation, docs/ALGORITHM.md "Growth only where data bound it").
// Header-only, no VTK.
//
// A point x with unit normal n is surrounded when the data points p within Radius of x that lie
// near its tangent plane (elevation |(p - x).n| at most MaxElevationTan x their distance along the
// plane) and face its way (n_p.n at least MinNormalDot) leave no empty arc of directions around
// x wider than MaxEmptyAngle. The directions are counted in Sectors equal sectors of the plane, so
// an arc is empty when its sectors hold no such point.
// - Inside a hole, or a band between two views, the rims lie all around a point of the fill.
// - Past a free rim (an ear, a fin, the edge of a scanned sheet) the data lie behind the front
//   only: the empty arc is half the circle.
// - The other sheet of a thin part lies below the plane, and its normals face the other way, so
//   it does not count.
#ifndef pcc_Surround_h
#define pcc_Surround_h

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

namespace pcc
{

struct SurroundOptions
{
  double Radius = 1.0;
  double MaxElevationTan = 1.0;
  double MinNormalDot = 0.5;
  double MaxEmptyAngle = 2.6; ///< radians
};

/// The number of sectors of Surrounded: 72 (5 degrees each).
constexpr int SurroundSectors = 72;

/**
 * The widest empty arc of directions around x (see above), in radians, and in `middle` the unit
 * direction on the tangent plane through its middle (zero when no direction or every direction
 * is empty).
 * `near(f)` calls f(index, xyz pointer) for every candidate data point (a superset of those
 * within Radius, as BucketedPoints::Candidates does), and normals[3 * index] is the unit normal
 * of that candidate.
 */
template<class Near>
double WidestEmptyArc(const double x[3], const double n[3], Near&& near, const double* normals,
  const SurroundOptions& options, double middle[3])
{
  constexpr double Pi = 3.14159265358979323846;
  const Eigen::Vector3d normal(n[0], n[1], n[2]);
  const Eigen::Vector3d u = normal.unitOrthogonal();
  const Eigen::Vector3d v = normal.cross(u);
  const double radius2 = options.Radius * options.Radius;
  std::array<bool, SurroundSectors> hit{};
  near(
    [&](std::int64_t index, const double* p)
    {
      const Eigen::Vector3d d(p[0] - x[0], p[1] - x[1], p[2] - x[2]);
      const double r2 = d.squaredNorm();
      if (r2 > radius2 || r2 == 0.0)
      {
        return;
      }
      const double* q = normals + 3 * index;
      if (q[0] * n[0] + q[1] * n[1] + q[2] * n[2] < options.MinNormalDot)
      {
        return;
      }
      const double elevation = d.dot(normal);
      const double a = d.dot(u);
      const double b = d.dot(v);
      const double planar = std::sqrt(a * a + b * b);
      if (planar == 0.0 || std::abs(elevation) > options.MaxElevationTan * planar)
      {
        return;
      }
      const double turn = (std::atan2(b, a) + Pi) / (2.0 * Pi);
      const int sector = std::min(static_cast<int>(turn * SurroundSectors), SurroundSectors - 1);
      hit[sector] = true;
    });
  // The longest circular run of empty sectors, and where it ends.
  int longest = 0;
  int end = 0;
  int run = 0;
  for (int s = 0; s < 2 * SurroundSectors && longest < SurroundSectors; ++s)
  {
    run = hit[s % SurroundSectors] ? 0 : run + 1;
    if (run > longest)
    {
      longest = run;
      end = s;
    }
  }
  const double sector = 2.0 * Pi / SurroundSectors;
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  if (longest > 0 && longest < SurroundSectors)
  {
    // Sector k covers the angles from k x sector - Pi on; the run covers end - longest + 1 to end.
    const double angle = (end + 1 - 0.5 * longest) * sector - Pi;
    direction = std::cos(angle) * u + std::sin(angle) * v;
  }
  std::copy_n(direction.data(), 3, middle);
  return longest * sector;
}

/// Whether the data around x surround it (see above and WidestEmptyArc).
template<class Near>
bool Surrounded(const double x[3], const double n[3], Near&& near, const double* normals,
  const SurroundOptions& options)
{
  double middle[3];
  return WidestEmptyArc(x, n, std::forward<Near>(near), normals, options, middle) <=
    options.MaxEmptyAngle;
}
} // namespace pcc
#endif
