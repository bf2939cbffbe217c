// Weighted locally optimal projection (WLOP), exactly as the paper's Appendix I writes it (not
// CGAL's variant, which drops the 1/r of the attraction, uses 1/r^2 in the repulsion and 4/h^2 in
// theta). Header-only, no VTK.
//
// With support radius h, theta(r) = exp(-16 r^2 / h^2). Every sum runs over the neighbours closer
// than the cut-off c = WLOPCutoffFraction x h = 3h/4 only, where theta(c) = e^-9 ~ 1.2e-4: on a
// surface the weight beyond c is a fraction e^-9 of a density sum and erfc(3) ~ 2.2e-5 of an
// attraction or repulsion sum (whose 1/r cancels the 2 pi r of the area element), far below any
// sampling noise, and a query of radius 3h/4 returns 0.56 x the neighbours of one of radius h:
// the density pass over the input, the dominant cost, is that much faster.
//
// - Input density: v_j = 1 + sum_{l != j, |p_j - p_l| < c} theta(|p_j - p_l|).
// - Particle density: w_q likewise over the particles.
// - One update of particle x_i (r_ij = |x_i - p_j|, r_iq = |x_i - x_q|):
//     x_i <- [sum_j p_j theta_ij / (v_j r_ij)] / [sum_j theta_ij / (v_j r_ij)]
//          + mu [sum_{q != i} w_q theta_iq (x_i - x_q) / r_iq] / [sum_{q != i} w_q theta_iq / r_iq]
//
// Coincident points (r -> 0): in the attraction r is clamped to MinimumDistanceFraction x h, so a
// point on top of the particle gets a large but finite weight and pulls it onto itself; in the
// repulsion a particle closer than that is skipped, since it gives no direction to move away in.
// Sums run in neighbour order, so a result depends only on the data and the order of the lists.
// The thetas of a walk are computed in blocks by ExpBlock (Kernels/Exp.h), not by std::exp
// (detail::ForEachWeight).
#ifndef pcc_WLOP_h
#define pcc_WLOP_h

#include "BucketedPoints.h"
#include "Exp.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

namespace pcc
{

/// Distances below this fraction of h count as coincident (see the file comment).
constexpr double WLOPMinimumDistanceFraction = 1e-6;

/// Sums run over neighbours closer than this fraction of h (see the file comment).
constexpr double WLOPCutoffFraction = 0.75;

/// The cut-off radius of every WLOP sum for support radius h: query neighbours within it.
inline double WLOPCutoff(double h)
{
  return WLOPCutoffFraction * h;
}

/// theta(r) = exp(-16 r^2 / h^2), h > 0, r < 6.6 h (ExpOf's range), as the kernels compute it.
inline double WLOPTheta(double r, double h)
{
  return ExpOf(-16.0 * r * r / (h * h));
}

namespace detail
{
inline double Distance2(const double* a, const double* b)
{
  const double dx = a[0] - b[0];
  const double dy = a[1] - b[1];
  const double dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}
} // namespace detail

/**
 * Candidate neighbours as `count` ids into the xyz triples `coordinates`. Every kernel below takes
 * its candidates as a callable `candidates(f)` that calls f(index, xyz pointer) once per
 * candidate, in a fixed order; this one is the plain list (a filter may pass a faster walk over
 * its locator's buckets instead). Candidates may include far points: the kernels test the
 * cut-off themselves.
 */
template<typename Index>
struct IdNeighbors
{
  const double* Coordinates;
  const Index* Ids;
  std::size_t Count;

  template<typename F>
  void operator()(F&& f) const
  {
    for (std::size_t n = 0; n < this->Count; ++n)
    {
      f(static_cast<std::int64_t>(this->Ids[n]), this->Coordinates + 3 * this->Ids[n]);
    }
  }
};

template<typename Index>
IdNeighbors<Index> Neighbors(const double* coordinates, const Index* ids, std::size_t count)
{
  return { coordinates, ids, count };
}

namespace detail
{
/// Whether a candidate walker also offers its walk as runs of consecutive indices and
/// coordinates (BucketedPoints::Candidates::Runs).
struct RunVisitor
{
  void operator()(std::int64_t, std::int64_t, const double*) const {}
};
template<typename Candidates, typename = void>
struct HasRuns : std::false_type
{
};
template<typename Candidates>
struct HasRuns<Candidates,
  std::void_t<decltype(std::declval<const Candidates&>().Runs(RunVisitor{}))>> : std::true_type
{
};

/**
 * Wraps a ForEachWeight callback that may also be called with weight 0, for a candidate beyond the
 * cut-off or the centre itself, and then adds nothing (x + 0 w = x to the bit): the walk then
 * calls it for every candidate of a run without a branch. The branch on the weight, a third of
 * whose candidates fail it in no pattern the predictor learns, was 11 % of a WLOP run.
 */
template<typename F>
struct ZeroWeightSafe
{
  F Function;

  template<typename... Arguments>
  void operator()(Arguments&&... arguments) const
  {
    this->Function(std::forward<Arguments>(arguments)...);
  }
};
template<typename F>
struct IsZeroWeightSafe : std::false_type
{
};
template<typename F>
struct IsZeroWeightSafe<ZeroWeightSafe<F>> : std::true_type
{
};

/**
 * The walk every WLOP sum is made of. For every candidate l other than `self` closer than
 * WLOPCutoff(h) to c, in candidate order: its weight w_l = weigh(theta_l, r_l^2, l), then
 * f(l, xyz pointer, w_l). Returns `sum` plus the weights, added in that order.
 *
 * Why blocks: the thetas are computed a block of candidates at a time (ExpBlock), and so are the
 * weights, in plain loops that the compiler vectorizes (weigh must be branch-free arithmetic,
 * positive for a positive theta; it also runs on candidates beyond the cut-off, whose weights
 * are then dropped). A walker with
 * runs (the bucket grids') hands over consecutive coordinates and indices, computed on as they
 * lie, and a left-out candidate gets weight 0, which the sum adds without a branch and without
 * changing a bit (x + 0 = x; within the cut-off theta >= e^-9, so every kept weight is
 * positive). The sum is kept in a register within a block: in f's captured variable it was
 * stored and reloaded at every candidate. Any other walker's candidates within the cut-off are
 * copied into a block first.
 */
template<typename Candidates, typename Weigh, typename F>
double ForEachWeight(const double* c, std::int64_t self, const Candidates& candidates, double h,
  Weigh&& weigh, F&& f, double sum = 0.0)
{
  constexpr std::int64_t block = 64;
  // Runs shorter than this (the particle grids' hold one or two points) take ExpOf inline: an
  // ExpBlock call each made the repulsion's densities slower than with std::exp.
  constexpr std::int64_t shortRun = 8;
  const double scale = -16.0 / (h * h);
  const double cutoff2 = WLOPCutoff(h) * WLOPCutoff(h);
  double r2s[block];
  double weight[block];
  if constexpr (HasRuns<Candidates>::value)
  {
    candidates.Runs(
      [&](std::int64_t begin, std::int64_t end, const double* first)
      {
        for (std::int64_t start = begin; start < end; start += block)
        {
          const double* xyz = first + 3 * (start - begin);
          const std::int64_t count = std::min(block, end - start);
          for (std::int64_t b = 0; b < count; ++b)
          {
            r2s[b] = Distance2(c, xyz + 3 * b);
          }
          for (std::int64_t b = 0; b < count; ++b)
          {
            // Clamped to the cut-off (whose candidates are dropped below), the argument lies in
            // [-9, 0], inside ExpBlock's range, for a walk of any radius.
            weight[b] = scale * (r2s[b] < cutoff2 ? r2s[b] : cutoff2);
          }
          if (count >= shortRun)
          {
            ExpBlock(weight, weight, static_cast<std::size_t>(count));
          }
          else
          {
            for (std::int64_t b = 0; b < count; ++b)
            {
              weight[b] = ExpOf(weight[b]);
            }
          }
          for (std::int64_t b = 0; b < count; ++b)
          {
            weight[b] = weigh(weight[b], r2s[b], start + b);
          }
          for (std::int64_t b = 0; b < count; ++b)
          {
            weight[b] = r2s[b] < cutoff2 ? weight[b] : 0.0;
          }
          if (self >= start && self < start + count)
          {
            weight[self - start] = 0.0;
          }
          double running = sum;
          for (std::int64_t b = 0; b < count; ++b)
          {
            running += weight[b];
            if constexpr (IsZeroWeightSafe<std::decay_t<F>>::value)
            {
              f(start + b, xyz + 3 * b, weight[b]);
            }
            else if (weight[b] > 0.0)
            {
              f(start + b, xyz + 3 * b, weight[b]);
            }
          }
          sum = running;
        }
      });
  }
  else
  {
    std::int64_t index[block];
    const double* point[block];
    std::int64_t count = 0;
    const auto flush = [&]
    {
      if (count == 0)
      {
        return;
      }
      // Within the cut-off the arguments lie in (-9, 0].
      ExpBlock(weight, weight, static_cast<std::size_t>(count));
      double running = sum;
      for (std::int64_t b = 0; b < count; ++b)
      {
        weight[b] = weigh(weight[b], r2s[b], index[b]);
        running += weight[b];
        f(index[b], point[b], weight[b]);
      }
      sum = running;
      count = 0;
    };
    candidates(
      [&](std::int64_t l, const double* p)
      {
        const double r2 = Distance2(c, p);
        if (r2 < cutoff2 && l != self)
        {
          index[count] = l;
          point[count] = p;
          r2s[count] = r2;
          weight[count] = scale * r2;
          if (++count == block)
          {
            flush();
          }
        }
      });
    flush();
  }
  return sum;
}

/// The weigh of ForEachWeight that keeps theta.
struct Theta
{
  double operator()(double theta, double, std::int64_t) const { return theta; }
};
} // namespace detail

/**
 * Density 1 + sum theta(|c - c_l|) over the candidates l other than `self` closer than
 * WLOPCutoff(h) to c. Serves both v_j (over the input points) and w_q (over the particles).
 */
template<typename Candidates>
double WLOPDensity(const double* c, std::int64_t self, const Candidates& candidates, double h)
{
  const auto none = [](std::int64_t, const double*, double) {};
  return detail::ForEachWeight(
    c, self, candidates, h, detail::Theta{}, detail::ZeroWeightSafe<decltype(none)>{ none }, 1.0);
}

/// WLOPDensity that also hands each term to `term(l, theta)`, in candidate order (a caller keeps
/// them for the WLOPRepulsion of the same point: WLOPThetaPairs).
template<typename Candidates, typename Term>
double WLOPDensity(
  const double* c, std::int64_t self, const Candidates& candidates, double h, Term&& term)
{
  return detail::ForEachWeight(
    c, self, candidates, h, detail::Theta{},
    [&](std::int64_t l, const double*, double theta) { term(l, theta); }, 1.0);
}

namespace detail
{
/// The candidates of a walk with runs, those with sorted indices in [Low, High) only.
template<typename Candidates>
struct ClippedRuns
{
  const Candidates& Walk;
  std::int64_t Low;
  std::int64_t High;

  template<typename F>
  void Runs(F&& f) const
  {
    this->Walk.Runs(
      [&](std::int64_t begin, std::int64_t end, const double* first)
      {
        const std::int64_t low = std::max(begin, this->Low);
        const std::int64_t high = std::min(end, this->High);
        if (low < high)
        {
          f(low, high, first + 3 * (low - begin));
        }
      });
  }
};
} // namespace detail

/**
 * The densities WLOPDensity(p_s, s, grid.Near(p_s, WLOPCutoff(h)), h) of the points of `grid`
 * with sorted indices in [begin, end), to the bit, with each pair of them within the cut-off
 * weighed once instead of twice (the input density of WLOP: the dominant single walk, 585-1100
 * neighbours per point on the 200k-point scans). A walk visits its candidates in increasing
 * sorted index and adds their thetas in that order; here, first each point of the range adds the
 * thetas of the points before `begin`, then the points of the range in increasing order each
 * add the thetas of the points after them, and hand each to the later point too when it lies in
 * the range: every density receives the same terms in the same order. The pairs that cross the
 * range's ends are still weighed from both sides; a caller splits the grid into a few ranges, one
 * per task, each holding many slabs of buckets. `density` is indexed by sorted index.
 */
inline void WLOPDensities(
  const BucketedPoints& grid, double h, std::int64_t begin, std::int64_t end, double* density)
{
  const double cutoff = WLOPCutoff(h);
  const BucketedPoints::Axis y = grid.GetAxis(1);
  const BucketedPoints::Axis z = grid.GetAxis(2);
  const std::int64_t row = grid.Divisions[0];
  const std::int64_t slab = row * grid.Divisions[1];
  // The bucket of the last point before the range (-1: none): a walk whose first row starts
  // after it has no candidate before `begin` (most points of the range: their first pass is
  // skipped).
  std::int64_t last = -1;
  if (begin > 0)
  {
    const auto after = std::upper_bound(
      grid.Offsets.begin(), grid.Offsets.end(), static_cast<std::uint32_t>(begin - 1));
    last = static_cast<std::int64_t>(after - grid.Offsets.begin()) - 1;
  }
  const auto none = [](std::int64_t, const double*, double) {};
  for (std::int64_t s = begin; s < end; ++s)
  {
    const double* p = &grid.Coordinates[3 * s];
    density[s] = 1.0;
    const std::int64_t first = z.Index(p[2] - cutoff, -1) * slab + y.Index(p[1] - cutoff, -1) * row;
    if (first <= last)
    {
      const auto walk = grid.Near(p, cutoff);
      density[s] =
        detail::ForEachWeight(p, -1, detail::ClippedRuns<decltype(walk)>{ walk, 0, begin }, h,
          detail::Theta{}, detail::ZeroWeightSafe<decltype(none)>{ none }, 1.0);
    }
  }
  const std::int64_t size = static_cast<std::int64_t>(grid.Ids.size());
  for (std::int64_t s = begin; s < end; ++s)
  {
    const double* p = &grid.Coordinates[3 * s];
    const auto walk = grid.Near(p, cutoff);
    // A later point beyond the range, or beyond the cut-off (theta 0), takes nothing.
    const auto share = [&](std::int64_t l, const double*, double theta)
    {
      if (l < end)
      {
        density[l] += theta;
      }
    };
    density[s] =
      detail::ForEachWeight(p, -1, detail::ClippedRuns<decltype(walk)>{ walk, s + 1, size }, h,
        detail::Theta{}, detail::ZeroWeightSafe<decltype(share)>{ share }, density[s]);
  }
}

/**
 * The neighbours of one particle with their theta already known: `Pairs(f)` calls
 * f(index, xyz pointer, theta) for every other particle closer than the cut-off, as WLOPDensity
 * at that particle handed them over (the same candidates in the same order, so WLOPRepulsion
 * sums exactly what it would from a walk). A repulsion computes each density and then each
 * particle's repulsion over the same pairs: kept, the pairs cost their exp once.
 */
template<typename Pairs>
struct WLOPThetaPairs
{
  Pairs Walk;
};

/**
 * The attraction term of the update of the particle at `x`: the average of the candidate input
 * points p_j closer than WLOPCutoff(h), weighted by theta / (v_j r) with r clamped below at
 * WLOPMinimumDistanceFraction x h; `density` holds v_j by candidate index (nullptr: every
 * v_j = 1, i.e. LOP's attraction). Writes it to `result` and returns true; returns false, with
 * `result` = x, when no input point is within the cut-off (the attraction, and so the update, is
 * undefined there: the particle stays).
 */
template<typename Candidates>
bool WLOPAttraction(const double x[3], const Candidates& candidates, const double* density,
  double h, double result[3])
{
  const double rMin = WLOPMinimumDistanceFraction * h;
  double sum[3] = { 0.0, 0.0, 0.0 };
  const auto weigh = [&](double theta, double r2, std::int64_t j)
  { return theta / ((density ? density[j] : 1.0) * std::max(std::sqrt(r2), rMin)); };
  const auto add = [&](std::int64_t, const double* p, double weight)
  {
    sum[0] += weight * p[0];
    sum[1] += weight * p[1];
    sum[2] += weight * p[2];
  };
  const double weightSum = detail::ForEachWeight(
    x, -1, candidates, h, weigh, detail::ZeroWeightSafe<decltype(add)>{ add });
  for (int c = 0; c < 3; ++c)
  {
    result[c] = weightSum > 0.0 ? sum[c] / weightSum : x[c];
  }
  return weightSum > 0.0;
}

/**
 * The repulsion term of the update of the particle at `x` (candidate index `self`, skipped), as a
 * displacement:
 *   l = mu [sum_{q != self} w_q theta_iq (x - x_q) / r_iq] / [sum_{q != self} w_q theta_iq / r_iq]
 * over the candidates closer than WLOPCutoff(h), coincident ones (closer than
 * WLOPMinimumDistanceFraction x h) skipped; `density` holds w_q by candidate index. The paper's
 * repulsion operator (Section IV-C, eq. (1); Kernels/Repulsion.h) moves a particle by the
 * tangential part of l. Writes l to `result` and returns true; returns false, with l = 0, when no
 * other particle is within the cut-off.
 */
template<typename Pairs>
bool WLOPRepulsion(const double x[3], std::int64_t, const WLOPThetaPairs<Pairs>& pairs,
  const double* density, double h, double mu, double result[3])
{
  const double rMin = WLOPMinimumDistanceFraction * h;
  double sum[3] = { 0.0, 0.0, 0.0 };
  double weightSum = 0.0;
  pairs.Walk(
    [&](std::int64_t q, const double* xq, double theta)
    {
      const double r = std::sqrt(detail::Distance2(x, xq));
      if (r < rMin)
      {
        return;
      }
      const double weight = density[q] * theta / r;
      sum[0] += weight * (x[0] - xq[0]);
      sum[1] += weight * (x[1] - xq[1]);
      sum[2] += weight * (x[2] - xq[2]);
      weightSum += weight;
    });
  for (int c = 0; c < 3; ++c)
  {
    result[c] = weightSum > 0.0 ? mu * sum[c] / weightSum : 0.0;
  }
  return weightSum > 0.0;
}

/// The same over candidates, theta computed for each one closer than the cut-off.
template<typename Candidates>
bool WLOPRepulsion(const double x[3], std::int64_t self, const Candidates& candidates,
  const double* density, double h, double mu, double result[3])
{
  const auto walk = [&](auto&& f)
  {
    detail::ForEachWeight(x, self, candidates, h, detail::Theta{},
      [&](std::int64_t q, const double* xq, double theta) { f(q, xq, theta); });
  };
  return WLOPRepulsion(x, self, WLOPThetaPairs<decltype(walk)>{ walk }, density, h, mu, result);
}

/**
 * One WLOP update of the particle at `x` (candidate index `self` among the particles): the
 * attraction over the candidate input points `points` with densities v_j (see WLOPAttraction),
 * plus the repulsion over the candidate particles `particles` with densities w_q and weight mu
 * in [0, 0.5) (see WLOPRepulsion; mu = 0 gives the attraction alone, the projection onto the
 * input). Writes the new position to `result`; returns false, with `result` = x, when no input
 * point is within the cut-off.
 */
template<typename Points, typename Particles>
bool WLOPUpdate(const double x[3], std::int64_t self, const Points& points,
  const double* pointDensity, const Particles& particles, const double* particleDensity, double h,
  double mu, double result[3])
{
  if (!WLOPAttraction(x, points, pointDensity, h, result))
  {
    return false;
  }
  if (mu > 0.0)
  {
    double repulsion[3];
    WLOPRepulsion(x, self, particles, particleDensity, h, mu, repulsion);
    for (int c = 0; c < 3; ++c)
    {
      result[c] += repulsion[c];
    }
  }
  return true;
}

} // namespace pcc

#endif
