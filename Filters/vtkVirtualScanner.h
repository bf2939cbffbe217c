/**
 * @class   vtkVirtualScanner
 * @brief   scan a triangle mesh like a real range scanner: a raw point cloud with a known answer
 *
 * vtkVirtualScanner casts rays from a ring of perspective cameras at the input triangle mesh
 * (polygons and strips are triangulated first) and keeps the FIRST hit of each ray, so
 * everything a real scanner cannot see is missing: cavities, the far side of self-occluding
 * parts, the space between the legs of a body scanned from the front and the back (the paper's
 * Fig. 3 and 8). On top of that it models what makes raw scans hard to consolidate:
 *
 * - Views: NumberOfViews cameras on a ring around the axis UpAxis through the centre of the
 *   bounding box of the triangle corners (vertices that no triangle uses count nowhere), at
 *   CameraDistance x its diagonal from it, looking at it.
 *   View i sits at azimuth 360 i / NumberOfViews degrees (right-handed about UpAxis) and
 *   Elevation degrees above the ring's plane. View 0 looks along +y when UpAxis is z, along +z
 *   when it is x, along +x when it is y; the default two views are a body scanner's front and
 *   back. Each view's field of view is fitted to the projected triangle corners (with a 2 %
 *   margin), so the object fills the image. One ray per pixel, through a random (jittered)
 *   position inside the pixel.
 * - Density: the image resolution (the same angular pixel size for all views) is chosen so that
 *   the number of surface points over all views is TargetNumberOfPoints within 2 % (a coarse
 *   pre-pass estimates the coverage, then up to three passes rescale; each pass costs one
 *   render per view). A warning reports the achieved and target counts when the last pass
 *   still misses the tolerance.
 * - Incidence: a hit whose angle between the ray and the surface normal exceeds
 *   MaximumIncidenceAngle is dropped; otherwise it is kept with probability
 *   cos(angle)^IncidenceFalloff. Grazing parts of the surface are sparse or missing.
 * - Depth noise: Gaussian, along the ray, of standard deviation DepthNoise x diagonal.
 * - Outliers: round(OutlierFraction x surface points) points uniform in the bounding box grown
 *   by 2.5 % of the diagonal on every side, and round(NearOutlierFraction x surface points)
 *   near outliers (the paper's Fig. 10 experiment): each is a randomly chosen surface hit
 *   (before noise) moved along its true normal, to either side with equal probability, by a
 *   distance uniform in [0.25, 1] x NearOutlierRange x diagonal. They fill a shell around the
 *   surface; the 0.25 lower bound keeps them out of the band where they would be
 *   indistinguishable from depth noise.
 *
 * The surface normal is the input's point normals ("Normals", the active normals) interpolated
 * at the hit when the input has them, else the triangle's normal from its winding: an
 * outward-oriented mesh (as vtkSampleShapeSource makes) gives outward normals.
 *
 * Output: double points for double-precision input points, float points otherwise (the hits
 * are computed in double either way), one vertex cell per point, surface points first (view by
 * view, pixel row by row), then the box outliers, then the near outliers. Point data: "IsOutlier"
 * (unsigned char: 0 surface point, 1 box outlier, 2 near outlier), "ViewIndex" (int: the view that
 * saw the point, -1 for outliers), "SensorPosition" (double[3]: the position of the camera that saw
 * the point; for a box outlier the camera of view i mod NumberOfViews, for a near outlier that of
 * the hit it was made from), and with GenerateTrueNormals "TrueNormals" (float[3], the true
 * unit outward normal at the hit, (0, 0, 0) for outliers), which is NOT set as the active
 * normals: a raw scan has none. Lengths named "fraction" are fractions of the diagonal
 * of the bounding box of the triangle corners.
 *
 * Bad input (no points, no polygons, a polygon or strip with fewer than 3 point ids or an id
 * outside the points, a NaN, infinite or larger than 1e100 coordinate, triangles whose corners
 * are all one point, i.e. a zero diagonal) gives an error and an empty output.
 *
 * @warning The rays of each view are cast in parallel with vtkSMPTools (bands of image rows);
 * every random draw is a pure function of (RandomSeed, view, pixel) or (RandomSeed, outlier
 * index), so the output is the same bit for bit for any number of threads.
 *
 * @sa vtkSampleShapeSource vtkPointCloudQuality vtkMeanShiftOutlierRemoval
 */
#ifndef vtkVirtualScanner_h
#define vtkVirtualScanner_h

#include "PointCloudConsolidationModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class POINTCLOUDCONSOLIDATION_EXPORT vtkVirtualScanner : public vtkPolyDataAlgorithm
{
public:
  static vtkVirtualScanner* New();
  vtkTypeMacro(vtkVirtualScanner, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Number of cameras on the ring. Default 2 (front and back), range [1, 360].
   */
  vtkSetClampMacro(NumberOfViews, int, 1, 360);
  vtkGetMacro(NumberOfViews, int);
  ///@}

  ///@{
  /**
   * Axis of the ring of cameras (0 = x, 1 = y, 2 = z), the scanner's "up". Default 2 (z).
   */
  vtkSetClampMacro(UpAxis, int, 0, 2);
  vtkGetMacro(UpAxis, int);
  void SetUpAxisToX() { this->SetUpAxis(0); }
  void SetUpAxisToY() { this->SetUpAxis(1); }
  void SetUpAxisToZ() { this->SetUpAxis(2); }
  ///@}

  ///@{
  /**
   * Height of the cameras above the ring's plane, as an angle seen from the centre, in degrees
   * (positive: above, looking down). Default 0, range [-89, 89].
   */
  vtkSetClampMacro(Elevation, double, -89.0, 89.0);
  vtkGetMacro(Elevation, double);
  ///@}

  ///@{
  /**
   * Distance of the cameras from the bounding-box centre, as a fraction of the bounding-box
   * diagonal. Default 1.5, range [0.55, 100] (at least 0.55 keeps the cameras outside the
   * object's bounding sphere).
   */
  vtkSetClampMacro(CameraDistance, double, 0.55, 100.0);
  vtkGetMacro(CameraDistance, double);
  ///@}

  ///@{
  /**
   * Number of surface points wanted over all views (outliers come on top). Met within 2 %
   * (within 2 sqrt(TargetNumberOfPoints) for small targets), unless the visible surface covers
   * so little of the images that more than 20 x TargetNumberOfPoints + 2^20 rays would be
   * needed (a warning then reports the shortfall). Default 100000, range [1, 10000000].
   */
  vtkSetClampMacro(TargetNumberOfPoints, vtkIdType, 1, 10000000);
  vtkGetMacro(TargetNumberOfPoints, vtkIdType);
  ///@}

  ///@{
  /**
   * Standard deviation of the Gaussian depth noise along each ray, as a fraction of the
   * bounding-box diagonal. Default 0.001, range [0, 0.1].
   */
  vtkSetClampMacro(DepthNoise, double, 0.0, 0.1);
  vtkGetMacro(DepthNoise, double);
  ///@}

  ///@{
  /**
   * A hit at incidence angle a (between the ray and the surface normal) is kept with
   * probability cos(a)^IncidenceFalloff; 0 keeps every hit below MaximumIncidenceAngle.
   * Default 1, range [0, 10].
   */
  vtkSetClampMacro(IncidenceFalloff, double, 0.0, 10.0);
  vtkGetMacro(IncidenceFalloff, double);
  ///@}

  ///@{
  /**
   * Hits at a larger incidence angle than this (degrees) are dropped. Default 80, range
   * [0, 90].
   */
  vtkSetClampMacro(MaximumIncidenceAngle, double, 0.0, 90.0);
  vtkGetMacro(MaximumIncidenceAngle, double);
  ///@}

  ///@{
  /**
   * Number of uniform outliers in the (grown) bounding box, as a fraction of the number of
   * surface points: exactly round(OutlierFraction x surface points). Default 0, range [0, 1].
   */
  vtkSetClampMacro(OutlierFraction, double, 0.0, 1.0);
  vtkGetMacro(OutlierFraction, double);
  ///@}

  ///@{
  /**
   * Number of near outliers, as a fraction of the number of surface points: exactly
   * round(NearOutlierFraction x surface points). Default 0, range [0, 1].
   */
  vtkSetClampMacro(NearOutlierFraction, double, 0.0, 1.0);
  vtkGetMacro(NearOutlierFraction, double);
  ///@}

  ///@{
  /**
   * Largest distance of a near outlier from the surface, as a fraction of the bounding-box
   * diagonal; the smallest is a quarter of it. Default 0.02 (the paper's Fig. 10), range
   * [0, 0.5].
   */
  vtkSetClampMacro(NearOutlierRange, double, 0.0, 0.5);
  vtkGetMacro(NearOutlierRange, double);
  ///@}

  ///@{
  /**
   * Seed of every random draw (pixel jitter, incidence dropout, noise, outliers). Default 1,
   * range [0, VTK_INT_MAX].
   */
  vtkSetClampMacro(RandomSeed, int, 0, VTK_INT_MAX);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /**
   * Add the "TrueNormals" array (not as the active normals). Default on.
   */
  vtkSetMacro(GenerateTrueNormals, vtkTypeBool);
  vtkGetMacro(GenerateTrueNormals, vtkTypeBool);
  vtkBooleanMacro(GenerateTrueNormals, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Results of the last execution: surface points, box outliers, near outliers.
   */
  vtkGetMacro(NumberOfSurfacePoints, vtkIdType);
  vtkGetMacro(NumberOfOutliers, vtkIdType);
  vtkGetMacro(NumberOfNearOutliers, vtkIdType);
  ///@}

  ///@{
  /**
   * Angular size of a pixel at the image centre (radians) and the number of rays (pixels,
   * summed over the views) of the pass that produced the output.
   */
  vtkGetMacro(ComputedPixelAngle, double);
  vtkGetMacro(ComputedNumberOfRays, vtkIdType);
  ///@}

protected:
  vtkVirtualScanner() = default;
  ~vtkVirtualScanner() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfViews = 2;
  int UpAxis = 2;
  double Elevation = 0.0;
  double CameraDistance = 1.5;
  vtkIdType TargetNumberOfPoints = 100000;
  double DepthNoise = 0.001;
  double IncidenceFalloff = 1.0;
  double MaximumIncidenceAngle = 80.0;
  double OutlierFraction = 0.0;
  double NearOutlierFraction = 0.0;
  double NearOutlierRange = 0.02;
  int RandomSeed = 1;
  vtkTypeBool GenerateTrueNormals = 1;

  vtkIdType NumberOfSurfacePoints = 0;
  vtkIdType NumberOfOutliers = 0;
  vtkIdType NumberOfNearOutliers = 0;
  double ComputedPixelAngle = 0.0;
  vtkIdType ComputedNumberOfRays = 0;

private:
  vtkVirtualScanner(const vtkVirtualScanner&) = delete;
  void operator=(const vtkVirtualScanner&) = delete;
};

#endif
