// Points sorted by the buckets of a uniform grid, so that the candidates of a radius query are a
// few runs of contiguous coordinates. Header-only, no VTK: the filters fill it with
// vtkPointCloudUtilities::BucketPoints (the grid rule of vtkStaticPointLocator), and the
// kernels (WLOP, APSS, the repulsion, the up-sampling's and the selection's neighbour searches)
// walk it instead of an id list. Why: on the 200k-point scans a radius query of WLOP returns
// about a thousand points, and copying their ids into a list and then reading scattered
// coordinates costs more than the kernel's arithmetic; here the buckets of one grid row are
// consecutive and so are their points.
//
// Bucket b = i + j Divisions[0] + k Divisions[0] Divisions[1] holds the sorted points
// [Offsets[b], Offsets[b + 1]); a coordinate falls in bucket index
// clamp(int((x - Origin) InverseSpacing), 0, Divisions - 1) per axis, the binning's rule, so
// a point within r of x lies in a bucket between those of x - r and x + r on every axis (the box
// is widened by a millionth of a bucket, so that a point on a bucket face is never lost to the
// rounding of x +- r).
#ifndef pcc_BucketedPoints_h
#define pcc_BucketedPoints_h

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace pcc
{

struct BucketedPoints
{
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double InverseSpacing[3] = { 1.0, 1.0, 1.0 };
  int Divisions[3] = { 1, 1, 1 };
  /// One entry per bucket, plus one (default: one empty). 32 bits: the grids hold fewer than
  /// 2^32 points and buckets (vtkPointCloudUtilities::BucketPoints), and at the peak of a
  /// consolidation the offsets of the final refinement's grid were 13 MB in 64 bits.
  std::vector<std::uint32_t> Offsets{ 0, 0 };
  std::vector<double> Coordinates; ///< xyz of the points in bucket order
  std::vector<std::int64_t> Ids;   ///< the input id of each sorted point

  /// The candidates of a query of `radius` around x, as a callable for the WLOP kernels: it calls
  /// f(sorted index, xyz pointer) for every point of the buckets that the ball may touch. Rows of
  /// buckets along the first axis are walked as one run each, trimmed to the chord of the ball
  /// at the row's nearest distance (about 1.5 candidates per point inside the ball with buckets
  /// of a quarter of the radius, instead of 2 for the whole box).
  struct Candidates
  {
    const BucketedPoints* Grid;
    double Center[3];
    double Radius;

    /// The walk as runs of consecutive sorted indices: f(begin, end, xyz pointer of begin) for
    /// each row of buckets, in the order operator() visits the points.
    template<typename F>
    void Runs(F&& f) const
    {
      const BucketedPoints& g = *this->Grid;
      const Axis x = g.GetAxis(0);
      const Axis y = g.GetAxis(1);
      const Axis z = g.GetAxis(2);
      const std::int64_t row = g.Divisions[0];
      const std::int64_t slab = row * g.Divisions[1];
      const double r2 = this->Radius * this->Radius;
      const int lowK = z.Index(this->Center[2] - this->Radius, -1);
      const int highK = z.Index(this->Center[2] + this->Radius, 1);
      const int lowJ = y.Index(this->Center[1] - this->Radius, -1);
      const int highJ = y.Index(this->Center[1] + this->Radius, 1);
      for (int k = lowK; k <= highK; ++k)
      {
        const double dz = z.Gap(this->Center[2], k);
        for (int j = lowJ; j <= highJ; ++j)
        {
          const double dy = y.Gap(this->Center[1], j);
          const double rest = r2 - dy * dy - dz * dz;
          if (rest < 0.0)
          {
            continue;
          }
          const double chord = std::sqrt(rest);
          const std::int64_t base = j * row + k * slab;
          const std::int64_t begin = g.Offsets[base + x.Index(this->Center[0] - chord, -1)];
          const std::int64_t end = g.Offsets[base + x.Index(this->Center[0] + chord, 1) + 1];
          if (begin < end)
          {
            f(begin, end, g.Coordinates.data() + 3 * begin);
          }
        }
      }
    }

    template<typename F>
    void operator()(F&& f) const
    {
      this->Runs(
        [&](std::int64_t begin, std::int64_t end, const double* xyz)
        {
          for (std::int64_t s = begin; s < end; ++s, xyz += 3)
          {
            f(s, xyz);
          }
        });
    }
  };

  Candidates Near(const double x[3], double radius) const
  {
    return { this, { x[0], x[1], x[2] }, radius };
  }

  /**
   * The `count` points nearest to x (all of them if there are fewer) as pairs (squared
   * distance, input id), sorted by distance and then id, written to `nearest`: a walk of the ball
   * of `radius` around x, doubled until the ball holds `count` points or covers the grid. The
   * result does not depend on `radius` (any ball holding `count` points holds the `count`
   * nearest; ties are broken by id), only the work does: start at about the expected distance
   * of the farthest of them.
   */
  void Nearest(const double x[3], std::size_t count, double radius,
    std::vector<std::pair<double, std::int64_t>>& nearest) const
  {
    this->NearestBy(x, count, radius, nearest, [this](std::int64_t s) { return this->Ids[s]; });
  }

  /// Nearest with sorted indices instead of input ids (ties broken by sorted index): for a
  /// caller that then reads the points' data in bucket order, which neighbours share, instead of
  /// at scattered ids.
  void NearestSorted(const double x[3], std::size_t count, double radius,
    std::vector<std::pair<double, std::int64_t>>& nearest) const
  {
    this->NearestBy(x, count, radius, nearest, [](std::int64_t s) { return s; });
  }

  /// Nearest, naming each point by key(sorted index).
  template<typename Key>
  void NearestBy(const double x[3], std::size_t count, double radius,
    std::vector<std::pair<double, std::int64_t>>& nearest, Key&& key) const
  {
    nearest.clear();
    count = std::min(count, this->Ids.size());
    if (count == 0)
    {
      return;
    }
    // The squared distance from x to the farthest corner of the grid: a ball that large holds
    // every point.
    double cover2 = 0.0;
    double bucket = 0.0;
    for (int axis = 0; axis < 3; ++axis)
    {
      const double size =
        this->InverseSpacing[axis] > 0.0 ? this->Divisions[axis] / this->InverseSpacing[axis] : 0.0;
      const double reach = std::max(
        std::abs(x[axis] - this->Origin[axis]), std::abs(this->Origin[axis] + size - x[axis]));
      cover2 += reach * reach;
      bucket = std::max(bucket, size / this->Divisions[axis]);
    }
    if (!(radius > 0.0))
    {
      radius = bucket > 0.0 ? bucket : 1.0;
    }
    for (;;)
    {
      const double r2 = radius * radius;
      // Every candidate of a run written, the count advanced by d2 <= r2: no branch on it (a
      // fifth to a half of a walk's candidates lie outside the ball, in no pattern the branch
      // predictor learns).
      std::size_t found = 0;
      this->Near(x, radius).Runs(
        [&](std::int64_t begin, std::int64_t end, const double* p)
        {
          if (nearest.size() < found + static_cast<std::size_t>(end - begin))
          {
            nearest.resize(2 * (found + static_cast<std::size_t>(end - begin)));
          }
          for (std::int64_t s = begin; s < end; ++s, p += 3)
          {
            const double dx = p[0] - x[0];
            const double dy = p[1] - x[1];
            const double dz = p[2] - x[2];
            const double d2 = dx * dx + dy * dy + dz * dz;
            nearest[found] = { d2, key(s) };
            found += d2 <= r2;
          }
        });
      nearest.resize(found);
      // Negated: a NaN coordinate stops too.
      if (nearest.size() >= count || !(r2 < cover2))
      {
        break;
      }
      radius *= 2.0;
    }
    // The pairs are distinct (ids are), so the first `count` in order are unique. A selection
    // and a sort of those: partial_sort's heap was a tenth of the up-sampling's time.
    std::nth_element(nearest.begin(), nearest.begin() + (count - 1), nearest.end());
    nearest.resize(count);
    std::sort(nearest.begin(), nearest.end());
  }

  /**
   * The squared distance from x to the nearest point within `radius` of it, or infinity when
   * there is none. Walks balls of growing radius, from `start` doubling up to `radius`: a
   * ball that holds a point holds the nearest, so a query near the points reads a few buckets
   * (a walk of the whole radius, or vtkStaticPointLocator::FindClosestPointWithinRadius, reads
   * every point within it: thousands when it is the consolidation's reach).
   */
  double NearestDistance2(const double x[3], double radius, double start) const
  {
    const double infinity = std::numeric_limits<double>::infinity();
    // A start that is not positive walks the whole radius at once (doubling 0 never ends).
    for (double r = start > 0.0 ? std::min(start, radius) : radius;; r = std::min(2.0 * r, radius))
    {
      double nearest = r * r;
      bool found = false;
      this->Near(x, r)(
        [&](std::int64_t, const double* p)
        {
          const double dx = p[0] - x[0];
          const double dy = p[1] - x[1];
          const double dz = p[2] - x[2];
          const double d2 = dx * dx + dy * dy + dz * dz;
          if (d2 <= nearest)
          {
            nearest = d2;
            found = true;
          }
        });
      // Negated: a NaN radius stops too.
      if (found || !(r < radius))
      {
        return found ? nearest : infinity;
      }
    }
  }

  /// One axis of the grid, with the bucket size and the margin (a millionth of a bucket; see the
  /// file comment) worked out: a walk takes them once, for every row it visits (their divisions
  /// were a tenth of the particle grids' walks, whose rows hold one or two points).
  struct Axis
  {
    double Origin;
    double InverseSpacing;
    double Size;   ///< 1 / InverseSpacing (0 on a flat axis)
    double Margin; ///< 1e-6 / InverseSpacing (0 on a flat axis)
    int Divisions;

    /// The bucket index of coordinate x, after moving x by the margin in the direction `side`
    /// (-1 or 1; 0: the bucket x falls in).
    int Index(double x, int side) const
    {
      const double t = (x + side * this->Margin - this->Origin) * this->InverseSpacing;
      // Compared as doubles first: a far coordinate must not overflow the int conversion.
      if (!(t > 0.0))
      {
        return 0;
      }
      return t >= this->Divisions ? this->Divisions - 1 : static_cast<int>(t);
    }

    /// Distance from coordinate x to bucket slab `i` (0 inside it), less the margin.
    double Gap(double x, int i) const
    {
      if (!(this->InverseSpacing > 0.0))
      {
        return 0.0;
      }
      const double low = this->Origin + i * this->Size;
      const double gap = std::max({ low - x, x - (low + this->Size), 0.0 });
      return std::max(gap - 1e-6 * this->Size, 0.0);
    }
  };

  Axis GetAxis(int axis) const
  {
    const double inverse = this->InverseSpacing[axis];
    return { this->Origin[axis], inverse, inverse > 0.0 ? 1.0 / inverse : 0.0,
      inverse > 0.0 ? 1e-6 / inverse : 0.0, this->Divisions[axis] };
  }
};

/**
 * The candidates of one walk kept: the sorted indices of the points of a grid within a radius of
 * a centre, in the walk's order (increasing sorted index). A filter gathers once around a
 * particle and walks the list many times (the APSS fits and projections of a repulsion step, and
 * of the next steps while the particle stays near the centre); any point within a smaller ball
 * around a nearby point is among them, in the same order as a walk of the buckets for that ball
 * would visit it, so the kernels' sums are the same either way. Reusable scratch.
 */
struct GatheredPoints
{
  const BucketedPoints* Grid = nullptr; ///< nullptr until the first Gather
  double Center[3] = { 0.0, 0.0, 0.0 };
  std::vector<std::int64_t> Ids;

  /// Replace the contents by the points of `grid` within `radius` of x.
  void Gather(const BucketedPoints& grid, const double x[3], double radius)
  {
    this->Grid = &grid;
    std::copy_n(x, 3, this->Center);
    this->Ids.clear();
    const double r2 = radius * radius;
    grid.Near(x, radius)(
      [&](std::int64_t s, const double* p)
      {
        const double dx = p[0] - x[0];
        const double dy = p[1] - x[1];
        const double dz = p[2] - x[2];
        if (dx * dx + dy * dy + dz * dz <= r2)
        {
          this->Ids.push_back(s);
        }
      });
  }

  /// The candidate walker: f(sorted index, xyz pointer) for every gathered point.
  template<typename F>
  void operator()(F&& f) const
  {
    const double* coordinates = this->Grid->Coordinates.data();
    for (const std::int64_t s : this->Ids)
    {
      f(s, coordinates + 3 * s);
    }
  }
};

} // namespace pcc

#endif
