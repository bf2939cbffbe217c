// The repulsion operator of the paper's Section IV-C: a particle moves tangentially along the
// algebraic sphere fitted at it (Kernels/APSS.h), pushed by the repulsion term of WLOP
// (Kernels/WLOP.h), and is projected back onto the APSS. Particles on the border of a hole have
// neighbours on one side only, so they are pushed into the hole along the extrapolated surface.
// Header-only, no VTK.
//
// One step for particle x_i with unit normal n_i (eqs. (1)-(6)):
// - l = WLOP's repulsion term (WLOPRepulsion, with mu); l' = l - (l . n_i) n_i.
// - Fit the APSS at x_i. Sphere (centre c, radius R): rotate x_i about the axis through c with
//   direction r = (x_i - c) x l' / |(x_i - c) x l'| by the angle of eq. (5),
//     varpi = min{ |l'| / (k |x_i - c|), Lavg / (k |x_i - c|), pi/4 },
//   k = 2 pi as printed (RepulsionAngleMode::AsPrinted) or k = 1 (ArcLength: the particle travels
//   an arc as long as |l'|, capped at Lavg). The rotation is Rodrigues' formula
//     v' = v cos(varpi) + (r x v) sin(varpi) + r (r . v)(1 - cos(varpi)),  v = x_i - c.
//   Plane: move by min{|l'|, Lavg} / k along l' (the limit of the rotation as R grows).
// - Then NumberOfProjections times: refit the APSS at the moved point and project onto it (eq. (6);
//   the plane case projects onto the plane), stopping early once a projection moves the point by
//   ProjectionTolerance or less.
// - The new normal is the gradient of the last fit at the final point, turned to agree with n_i.
// - RepulsionSurface::Quadric (our addition, used by the composite filter): where the height
//   quadric fitted at the particle (or, carried from its previous step, the one of its last
//   projection) has two clearly different curvatures, the same tangential move
//   as the plane's, then the projections onto APSSQuadricFit's quadric, which keeps a tube's two
//   curvatures where the sphere takes their mean; the sphere's step elsewhere.
//
// A particle does not move when no other particle repels it, when l' = 0, or when a fit on the
// way is degenerate or the rotation axis undefined (l' along x_i - c): it keeps its position and
// normal rather than risk leaving the surface.
#ifndef pcc_Repulsion_h
#define pcc_Repulsion_h

#include "APSS.h"
#include "WLOP.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace pcc
{

/// The two readings of eq. (5).
enum class RepulsionAngleMode
{
  AsPrinted, ///< varpi = min{|l'|, Lavg} / (2 pi |x - c|), at most pi/4
  ArcLength  ///< varpi = min{|l'|, Lavg} / |x - c|, at most pi/4
};

/// The surface a particle moves along.
enum class RepulsionSurface
{
  Sphere, ///< the paper's APSS (APSSFit): rotation about the sphere's centre, sphere projections
  Quadric ///< where the height quadric fitted at the particle is anisotropic (two different
          ///< curvatures), a tangent step and projections onto it (APSSQuadricFit; a projection
          ///< that finds no quadric leaves the particle where it is); the sphere's step elsewhere
};

/// A particle is moved along the quadric only where the quadric fitted at it is anisotropic
/// (APSSQuadricFitResult::IsAnisotropic with these): its curvatures
/// differ by more than 3/4 of the larger one, and that one bends the surface by more than 0.05
/// over h. Elsewhere, on a sphere-like or flat patch, the sphere is as faithful and has less
/// variance (four coefficients from the same points): on a coarse 10k sphere scan the quadric
/// everywhere cost residue 0 -> 0.05 % and p95 distance 0.09 -> 0.17 % of the diagonal. A ratio
/// of 1/2 was as good on the tubes (trefoil residue 0.48 % instead of 0.43 %). The choice is
/// made at every step, at the particle: made once per call (at the incoming positions), the
/// trefoil's residue doubled (0.96 %). A caller that keeps the particle's `anisotropic` state
/// (RepulsionStep) takes the choice from the quadric of the particle's previous step's last
/// projection, fitted within that projection's last move of where the particle now is: one fit
/// of three fewer a quadric step, the repulsion 15 % faster, and over nine trefoil scans the
/// same figures (means of the residue 0.36 / 0.18 % against 0.37 / 0.19 % on the test's and
/// the bench's scans; an earlier single-scan measurement, before the confidence weights, had
/// found 0.90 %: the trefoil's outcome is chaotic in such changes).
constexpr double RepulsionAnisotropyRatio = 0.75;
constexpr double RepulsionAnisotropyBend = 0.05;

/// What one repulsion step did.
enum class RepulsionOutcome
{
  Moved,
  NoRepulsion, ///< no other particle within the cut-off, or l' = 0
  Degenerate   ///< a fit was degenerate or the rotation undefined: the particle stays
};

/// The parameters of a repulsion step.
struct RepulsionSettings
{
  double SupportRadius = 0.0;  ///< h: WLOP's support (cut-off WLOPCutoff(h)) and the APSS weights
  double RepulsionMu = 0.45;   ///< mu of the repulsion term
  double AverageSpacing = 0.0; ///< Lavg of eq. (5)
  RepulsionAngleMode AngleMode = RepulsionAngleMode::AsPrinted;
  int NumberOfProjections = 3;
  /// The projections stop once one moves the point by this or less (world units; 0: always
  /// NumberOfProjections).
  double ProjectionTolerance = 0.0;
  RepulsionSurface Surface = RepulsionSurface::Sphere;
};

/// The divisor k of eq. (5): 2 pi as printed, 1 for the arc-length reading.
inline double RepulsionAngleDivisor(RepulsionAngleMode mode)
{
  return mode == RepulsionAngleMode::AsPrinted ? 2.0 * 3.14159265358979323846 : 1.0;
}

/// The rotation angle of eq. (5) for a tangential repulsion of length `tangentialLength` at
/// distance `distance` > 0 from the sphere's centre.
inline double RepulsionAngle(
  double tangentialLength, double averageSpacing, double distance, RepulsionAngleMode mode)
{
  const double k = RepulsionAngleDivisor(mode);
  const double quarter = 0.25 * 3.14159265358979323846;
  return std::min(std::min(tangentialLength, averageSpacing) / (k * distance), quarter);
}

/// Rodrigues' rotation of v about the unit axis `axis` (through the origin) by `angle`.
inline void RotateAboutAxis(const double v[3], const double axis[3], double angle, double out[3])
{
  const double cosine = std::cos(angle);
  const double sine = std::sin(angle);
  const double cross[3] = { axis[1] * v[2] - axis[2] * v[1], axis[2] * v[0] - axis[0] * v[2],
    axis[0] * v[1] - axis[1] * v[0] };
  const double dot = axis[0] * v[0] + axis[1] * v[1] + axis[2] * v[2];
  for (int c = 0; c < 3; ++c)
  {
    out[c] = v[c] * cosine + cross[c] * sine + axis[c] * dot * (1.0 - cosine);
  }
}

namespace detail
{
/// The move along the APSS sphere (or plane) fitted at x: rotation about the centre by eq. (5)'s
/// angle (the plane: x + step tangent, tangent of length `length`), then the
/// projections; the projected point and the last fit's unit normal. False where a fit is
/// degenerate or the rotation undefined.
template<typename SurfaceAt>
bool SphereStep(const double x[3], const double tangent[3], double length, double step,
  const APSSPoints& surface, SurfaceAt&& surfaceAt, const RepulsionSettings& settings,
  double projected[3], double normal[3])
{
  const double h = settings.SupportRadius;
  const APSSFitResult fit = APSSFit(x, surfaceAt(x), surface, h);
  double moved[3];
  if (fit.Shape == APSSShape::Sphere)
  {
    const double v[3] = { x[0] - fit.Center[0], x[1] - fit.Center[1], x[2] - fit.Center[2] };
    const double distance = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    double axis[3] = { v[1] * tangent[2] - v[2] * tangent[1], v[2] * tangent[0] - v[0] * tangent[2],
      v[0] * tangent[1] - v[1] * tangent[0] };
    const double axisLength = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    // l' along x - c: the particle's normal is far from the fit's, there is no tangent to turn in.
    if (!(axisLength > 1e-12 * distance * length))
    {
      return false;
    }
    for (double& a : axis)
    {
      a /= axisLength;
    }
    const double angle =
      RepulsionAngle(length, settings.AverageSpacing, distance, settings.AngleMode);
    double w[3];
    RotateAboutAxis(v, axis, angle, w);
    for (int c = 0; c < 3; ++c)
    {
      moved[c] = fit.Center[c] + w[c];
    }
  }
  else if (fit.Shape == APSSShape::Plane)
  {
    for (int c = 0; c < 3; ++c)
    {
      moved[c] = x[c] + step * tangent[c];
    }
  }
  else
  {
    return false;
  }
  APSSFitResult last = fit;
  return APSSProject(moved, surface, surfaceAt, h, settings.NumberOfProjections,
           settings.ProjectionTolerance, projected, &last) &&
    last.GetNormal(projected, normal);
}
} // namespace detail

/**
 * One repulsion step of particle `self` among the particles (xyz triples `particles`, unit
 * `normals`, WLOP densities `density` = w_q, all at the previous step, indexed like the
 * candidates). `neighbors` lists the candidate particles near it as the WLOP kernels take them
 * (at least those closer than the WLOP cut-off; the particle itself may be among them).
 * The APSS the particle moves along is the one of the oriented points that
 * `surfaceAt(const double y[3])` lists near y (at least those closer than SupportRadius; indices
 * into `surface`, its normals and confidences, as APSSFit takes them): the caller passes the
 * particles as they were before its first step, so that the surface stays put while the
 * particles move on it (fitted to the moving particles instead, it drifts like an iterated
 * smoothing: on a two-view scan of the two-legged shape the median distance of the particles to
 * the true surface grew from 0.012 % to 0.14 % of the diagonal in 40 steps).
 * Writes the new position and unit normal (the old ones unless the outcome is Moved).
 *
 * `anisotropic` (optional, RepulsionSurface::Quadric) carries the particle's choice of surface
 * from one step to the next: -1 unknown (the quadric is fitted at the particle to decide), 0 the
 * sphere, 1 the quadric. On return it holds the choice of the quadric fitted in the step's last
 * projection, or -1 after a sphere step or none (see RepulsionAnisotropyRatio).
 */
template<typename Particles, typename SurfaceAt>
RepulsionOutcome RepulsionStep(std::int64_t self, const double* particles, const double* normals,
  const double* density, const Particles& neighbors, const APSSPoints& surface,
  SurfaceAt&& surfaceAt, const RepulsionSettings& settings, double result[3],
  double resultNormal[3], signed char* anisotropic = nullptr)
{
  const double* x = particles + 3 * self;
  const double* n = normals + 3 * self;
  for (int c = 0; c < 3; ++c)
  {
    result[c] = x[c];
    resultNormal[c] = n[c];
  }
  const double h = settings.SupportRadius;

  double l[3];
  if (!WLOPRepulsion(x, self, neighbors, density, h, settings.RepulsionMu, l))
  {
    return RepulsionOutcome::NoRepulsion;
  }
  const double ln = l[0] * n[0] + l[1] * n[1] + l[2] * n[2];
  const double tangent[3] = { l[0] - ln * n[0], l[1] - ln * n[1], l[2] - ln * n[2] };
  const double length =
    std::sqrt(tangent[0] * tangent[0] + tangent[1] * tangent[1] + tangent[2] * tangent[2]);
  if (!(length > 0.0))
  {
    return RepulsionOutcome::NoRepulsion;
  }

  const double step =
    std::min(length, settings.AverageSpacing) / RepulsionAngleDivisor(settings.AngleMode) / length;
  double projected[3];
  double normal[3];
  const bool useQuadric = settings.Surface == RepulsionSurface::Quadric &&
    (anisotropic && *anisotropic >= 0
        ? *anisotropic == 1
        : APSSQuadricFit(x, surfaceAt(x), surface, h)
            .IsAnisotropic(h, RepulsionAnisotropyRatio, RepulsionAnisotropyBend));
  if (anisotropic)
  {
    *anisotropic = -1;
  }
  if (useQuadric)
  {
    // The plane's step (the same arc length as the sphere's rotation, to first order), then the
    // quadric's projections.
    double moved[3];
    for (int c = 0; c < 3; ++c)
    {
      moved[c] = x[c] + step * tangent[c];
    }
    APSSQuadricFitResult last;
    if (!APSSQuadricProject(moved, surface, surfaceAt, h, settings.NumberOfProjections,
          settings.ProjectionTolerance, projected, normal, &last))
    {
      return RepulsionOutcome::Degenerate;
    }
    if (anisotropic)
    {
      *anisotropic =
        last.IsAnisotropic(h, RepulsionAnisotropyRatio, RepulsionAnisotropyBend) ? 1 : 0;
    }
  }
  else if (!detail::SphereStep(
             x, tangent, length, step, surface, surfaceAt, settings, projected, normal))
  {
    return RepulsionOutcome::Degenerate;
  }
  const double sign = normal[0] * n[0] + normal[1] * n[1] + normal[2] * n[2] < 0.0 ? -1.0 : 1.0;
  for (int c = 0; c < 3; ++c)
  {
    result[c] = projected[c];
    resultNormal[c] = sign * normal[c];
  }
  return RepulsionOutcome::Moved;
}

} // namespace pcc

#endif
