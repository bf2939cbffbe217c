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
#ifndef pcc_WLOP_h
#define pcc_WLOP_h

#include <algorithm>
#include <cmath>
#include <cstddef>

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

/// theta(r) = exp(-16 r^2 / h^2), h > 0.
inline double WLOPTheta(double r, double h)
{
  return std::exp(-16.0 * r * r / (h * h));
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
 * Density 1 + sum theta(|c_self - c_l|) over the entries l of `neighbors` (count ids into the xyz
 * triples `coordinates`) other than `self` and closer than WLOPCutoff(h) to c_self. Serves both v_j
 * (over the input points) and w_q (over the particles).
 */
template<typename Index>
double WLOPDensity(
  const double* coordinates, Index self, const Index* neighbors, std::size_t count, double h)
{
  const double* c = coordinates + 3 * self;
  const double h2 = h * h;
  const double cutoff2 = WLOPCutoff(h) * WLOPCutoff(h);
  double density = 1.0;
  for (std::size_t n = 0; n < count; ++n)
  {
    const Index l = neighbors[n];
    if (l == self)
    {
      continue;
    }
    const double r2 = detail::Distance2(c, coordinates + 3 * l);
    if (r2 < cutoff2)
    {
      density += std::exp(-16.0 * r2 / h2);
    }
  }
  return density;
}

/**
 * One WLOP update of the particle at `x` (whose own index among the particles is `self`; it is
 * skipped in the repulsion sum).
 *
 * - points / pointDensity / pointIds / pointCount: the input points (xyz triples), their densities
 *   v_j (nullptr: every v_j = 1, i.e. LOP's attraction) and the ids of the candidates near x.
 * - particles / particleDensity / particleIds / particleCount: the particles at the current step,
 *   their densities w_q and the ids of the candidates near x.
 * - h: support radius; mu: repulsion weight, in [0, 0.5).
 *
 * Candidates at WLOPCutoff(h) or farther are ignored; mu = 0 gives the attraction alone (the
 * projection onto the input). Writes the new position to `result` and returns true; returns
 * false, with `result` = x, when no input point is within the cut-off (the attraction, and so the
 * update, is undefined there: the particle stays).
 */
template<typename Index>
bool WLOPUpdate(const double x[3], Index self, const double* points, const double* pointDensity,
  const Index* pointIds, std::size_t pointCount, const double* particles,
  const double* particleDensity, const Index* particleIds, std::size_t particleCount, double h,
  double mu, double result[3])
{
  const double h2 = h * h;
  const double cutoff2 = WLOPCutoff(h) * WLOPCutoff(h);
  const double rMin = WLOPMinimumDistanceFraction * h;

  double attraction[3] = { 0.0, 0.0, 0.0 };
  double attractionWeight = 0.0;
  for (std::size_t n = 0; n < pointCount; ++n)
  {
    const Index j = pointIds[n];
    const double* p = points + 3 * j;
    const double r2 = detail::Distance2(x, p);
    if (r2 >= cutoff2)
    {
      continue;
    }
    const double r = std::max(std::sqrt(r2), rMin);
    const double v = pointDensity ? pointDensity[j] : 1.0;
    const double weight = std::exp(-16.0 * r2 / h2) / (v * r);
    attraction[0] += weight * p[0];
    attraction[1] += weight * p[1];
    attraction[2] += weight * p[2];
    attractionWeight += weight;
  }
  if (attractionWeight == 0.0)
  {
    result[0] = x[0];
    result[1] = x[1];
    result[2] = x[2];
    return false;
  }

  double repulsion[3] = { 0.0, 0.0, 0.0 };
  double repulsionWeight = 0.0;
  for (std::size_t n = 0; n < particleCount; ++n)
  {
    const Index q = particleIds[n];
    if (q == self)
    {
      continue;
    }
    const double* xq = particles + 3 * q;
    const double r2 = detail::Distance2(x, xq);
    if (r2 >= cutoff2)
    {
      continue;
    }
    const double r = std::sqrt(r2);
    if (r < rMin)
    {
      continue;
    }
    const double weight = particleDensity[q] * std::exp(-16.0 * r2 / h2) / r;
    repulsion[0] += weight * (x[0] - xq[0]);
    repulsion[1] += weight * (x[1] - xq[1]);
    repulsion[2] += weight * (x[2] - xq[2]);
    repulsionWeight += weight;
  }

  for (int c = 0; c < 3; ++c)
  {
    result[c] = attraction[c] / attractionWeight;
    if (repulsionWeight > 0.0)
    {
      result[c] += mu * repulsion[c] / repulsionWeight;
    }
  }
  return true;
}

/**
 * The repulsion term of WLOPUpdate alone, as a displacement of the particle at `x` (index `self`,
 * skipped):
 *   l = mu [sum_{q != self} w_q theta_iq (x - x_q) / r_iq] / [sum_{q != self} w_q theta_iq / r_iq]
 * over the candidates closer than WLOPCutoff(h), coincident ones skipped, exactly as in
 * WLOPUpdate (the same sums in the same order: the result equals WLOPUpdate's second term bit for
 * bit). The paper's repulsion operator (Section IV-C, eq. (1); Kernels/Repulsion.h) moves a
 * particle by the tangential part of l. Writes l to `result` and returns true; returns false,
 * with l = 0, when no other particle is within the cut-off.
 */
template<typename Index>
bool WLOPRepulsion(const double x[3], Index self, const double* particles,
  const double* particleDensity, const Index* particleIds, std::size_t particleCount, double h,
  double mu, double result[3])
{
  const double h2 = h * h;
  const double cutoff2 = WLOPCutoff(h) * WLOPCutoff(h);
  const double rMin = WLOPMinimumDistanceFraction * h;
  double repulsion[3] = { 0.0, 0.0, 0.0 };
  double repulsionWeight = 0.0;
  for (std::size_t n = 0; n < particleCount; ++n)
  {
    const Index q = particleIds[n];
    if (q == self)
    {
      continue;
    }
    const double* xq = particles + 3 * q;
    const double r2 = detail::Distance2(x, xq);
    if (r2 >= cutoff2)
    {
      continue;
    }
    const double r = std::sqrt(r2);
    if (r < rMin)
    {
      continue;
    }
    const double weight = particleDensity[q] * std::exp(-16.0 * r2 / h2) / r;
    repulsion[0] += weight * (x[0] - xq[0]);
    repulsion[1] += weight * (x[1] - xq[1]);
    repulsion[2] += weight * (x[2] - xq[2]);
    repulsionWeight += weight;
  }
  for (int c = 0; c < 3; ++c)
  {
    result[c] = repulsionWeight > 0.0 ? mu * repulsion[c] / repulsionWeight : 0.0;
  }
  return repulsionWeight > 0.0;
}

} // namespace pcc

#endif
