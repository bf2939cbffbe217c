/**
 * @class   vtkPointCloudQuality
 * @brief   quality figures of a point set measured against a reference surface
 *
 * vtkPointCloudQuality compares a point set (input 0, any vtkPointSet) with the surface it should
 * describe (input 1, a vtkPolyData; polygons and strips are triangulated, vertices and lines
 * ignored) and, optionally, with the raw scan the point set was made from (input 2, any
 * vtkPointSet). It measures the figures by which a consolidation (Liu, Chan and Wang 2012) is
 * judged. Every length is a fraction of D, the bounding-box diagonal of the reference triangles:
 *
 * - accuracy: mean, median, 95th percentile and maximum of the exact distance from each point to
 *   the nearest reference triangle;
 * - outlier residue: the fraction of points farther than OutlierDistance from the surface;
 * - completeness: NumberOfSurfaceSamples area-uniform samples are drawn on the reference
 *   triangles; completeness at r (r = 0.005, 0.01, 0.02) is the fraction of samples whose nearest
 *   point of input 0 lies within r;
 * - hole fill (input 2 only): of the samples farther than HoleDistance from every raw point (the
 *   "hole samples"), the fraction that lie within HoleDistance of a point of input 0;
 * - uniformity: the distance of each point to its nearest other point (coincident points give
 *   0): its coefficient of variation (population standard deviation / mean) and its 95th
 *   percentile over its median;
 * - Chamfer distance, symmetric: 0.5 (mean point-to-surface distance + mean
 *   sample-to-nearest-point distance), over the same samples, as a fraction of D;
 * - border growth: the largest distance to the surface among the points whose nearest surface
 *   point lies on the reference's border (the edges that one triangle alone has; corners are
 *   matched by position, so a triangle soup is stitched first): how far the point set reaches
 *   past a true open border, such as a terrain tile's edge (0 when no point's nearest lies on the
 *   border, NaN for a closed reference). A stray outlier whose nearest surface point is on the
 *   border counts too: read it with the outlier residue;
 * - pieces: the number of pieces of input 0 (coincident points taken as one, points within 3 x
 *   the median distance to the nearest other joined) holding at least 0.1 % of its points
 *   each, and the number of pieces of the reference (triangles joined by shared corners):
 *   separate parts of the input that a point set bridged make it one piece fewer;
 * - the number of points, and D itself in world units.
 *
 * Percentiles interpolate linearly between order statistics (pcc::Percentile). A figure that is
 * undefined (no input 2, no hole sample, fewer than 2 points for uniformity, a zero median) is
 * NaN.
 *
 * Output 0 is input 0 with a point array "DistanceToSurface" (double, world units) and the figures
 * as field data, one 1-tuple vtkDoubleArray per figure, named Points, AccuracyMean,
 * AccuracyMedian, AccuracyP95, AccuracyMax, OutlierResidue, Completeness005, Completeness01,
 * Completeness02, HoleFill, HoleSamples, UniformityCV, UniformityP95OverMedian, Chamfer,
 * BorderGrowth, Pieces, ReferencePieces, Diagonal.
 * A vtkPolyData input keeps its cells (one vertex cell per point is added when it has none); any
 * other vtkPointSet becomes a vtkPolyData with one vertex cell per point. Output 1 is a vtkTable
 * with the same figures as rows: a "Figure" vtkStringArray and a "Value" vtkDoubleArray.
 *
 * Refused with an error and empty outputs: no input 0 points, no reference, a reference polygon
 * or strip with fewer than 3 point ids or an id outside its points, a reference without
 * triangles of non-zero area, and any point of the three inputs with a NaN, infinite or larger
 * than 1e100 coordinate (vtkPointCloudUtilities::CheckCellIds and CheckCoordinates).
 *
 * Defaults: NumberOfSurfaceSamples = 100000, RandomSeed = 1, OutlierDistance = 0.01,
 * HoleDistance = 0.01.
 *
 * @warning
 * The point and sample loops run in vtkSMPTools; the surface samples come from pcc::CounterRandom
 * indexed by sample, and every result is written by index and summed in index order, so the
 * figures are identical for any number of threads. The point-to-surface distance searches the
 * corners of the reference's triangles within (an upper bound of the distance) + (longest
 * triangle edge) / sqrt(3); triangles whose longest edge exceeds 4 times the median one are
 * searched apart, by a cell locator, so that a few big facets do not widen every search. So it
 * costs more the farther a point is from the surface (a cloud 1 % of D off it takes about three
 * times as long as one on it) and the more the triangle sizes vary. The closest-point searches
 * of the samples likewise cost more where the points have large holes.
 *
 * @sa
 * vtkVirtualScanner vtkIterativeConsolidation vtkStaticPointLocator vtkStaticCellLocator
 */
#ifndef vtkPointCloudQuality_h
#define vtkPointCloudQuality_h

#include "PointCloudConsolidationModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <limits> // For quiet_NaN

class vtkTable;

class POINTCLOUDCONSOLIDATION_EXPORT vtkPointCloudQuality : public vtkPolyDataAlgorithm
{
public:
  static vtkPointCloudQuality* New();
  vtkTypeMacro(vtkPointCloudQuality, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The reference surface (input port 1, required): a vtkPolyData whose polygons and strips are
   * the surface.
   */
  void SetReferenceConnection(vtkAlgorithmOutput* output);
  void SetReferenceData(vtkDataObject* input);
  ///@}

  ///@{
  /**
   * The raw scan that input 0 was made from (input port 2, optional): only the hole fill uses it.
   */
  void SetRawInputConnection(vtkAlgorithmOutput* output);
  void SetRawInputData(vtkDataObject* input);
  ///@}

  ///@{
  /**
   * Number of area-uniform samples drawn on the reference triangles for completeness, hole fill
   * and the Chamfer distance. Default 100000; range 1000 to 10000000.
   */
  vtkSetClampMacro(NumberOfSurfaceSamples, vtkIdType, 1000, 10000000);
  vtkGetMacro(NumberOfSurfaceSamples, vtkIdType);
  ///@}

  ///@{
  /**
   * Seed of the surface samples: the same seed gives the same samples, whatever the thread
   * count. Default 1; range 0 to VTK_INT_MAX.
   */
  vtkSetClampMacro(RandomSeed, int, 0, VTK_INT_MAX);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /**
   * A point farther than OutlierDistance x D from the surface counts as an outlier residue.
   * Default 0.01; range 0 to 1.
   */
  vtkSetClampMacro(OutlierDistance, double, 0.0, 1.0);
  vtkGetMacro(OutlierDistance, double);
  ///@}

  ///@{
  /**
   * A surface sample farther than HoleDistance x D from every raw point is a hole sample; it is
   * filled when a point of input 0 lies within HoleDistance x D. Default 0.01; range 0 to 1.
   */
  vtkSetClampMacro(HoleDistance, double, 0.0, 1.0);
  vtkGetMacro(HoleDistance, double);
  ///@}

  ///@{
  /**
   * Figures of the last update (NaN, or 0 for the counts, before one or after an error).
   * Lengths are fractions of GetDiagonal(); the others are fractions of points or samples, or
   * plain ratios.
   */
  vtkIdType GetNumberOfPoints() const { return this->NumberOfPoints; }
  double GetAccuracyMean() const { return this->AccuracyMean; }
  double GetAccuracyMedian() const { return this->AccuracyMedian; }
  double GetAccuracyP95() const { return this->AccuracyP95; }
  double GetAccuracyMax() const { return this->AccuracyMax; }
  double GetOutlierResidue() const { return this->OutlierResidue; }
  double GetHoleFill() const { return this->HoleFill; }
  vtkIdType GetNumberOfHoleSamples() const { return this->NumberOfHoleSamples; }
  double GetUniformityCV() const { return this->UniformityCV; }
  double GetUniformityP95OverMedian() const { return this->UniformityP95OverMedian; }
  double GetChamfer() const { return this->Chamfer; }
  double GetBorderGrowth() const { return this->BorderGrowth; }
  vtkIdType GetNumberOfPieces() const { return this->NumberOfPieces; }
  vtkIdType GetNumberOfReferencePieces() const { return this->NumberOfReferencePieces; }
  double GetDiagonal() const { return this->Diagonal; }
  ///@}

  ///@{
  /**
   * Completeness at radius GetCompletenessRadius(i) x D, i = 0, 1, 2 for radii 0.005, 0.01, 0.02
   * (NaN for any other i).
   */
  static constexpr int NumberOfCompletenessRadii = 3;
  double GetCompleteness(int i) const;
  static double GetCompletenessRadius(int i);
  ///@}

  /**
   * The figures as a table (output port 1).
   */
  vtkTable* GetFiguresOutput();

protected:
  vtkPointCloudQuality();
  ~vtkPointCloudQuality() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  vtkIdType NumberOfSurfaceSamples = 100000;
  int RandomSeed = 1;
  double OutlierDistance = 0.01;
  double HoleDistance = 0.01;

  vtkIdType NumberOfPoints = 0;
  double AccuracyMean = std::numeric_limits<double>::quiet_NaN();
  double AccuracyMedian = std::numeric_limits<double>::quiet_NaN();
  double AccuracyP95 = std::numeric_limits<double>::quiet_NaN();
  double AccuracyMax = std::numeric_limits<double>::quiet_NaN();
  double OutlierResidue = std::numeric_limits<double>::quiet_NaN();
  double Completeness[NumberOfCompletenessRadii] = { std::numeric_limits<double>::quiet_NaN(),
    std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN() };
  double HoleFill = std::numeric_limits<double>::quiet_NaN();
  vtkIdType NumberOfHoleSamples = 0;
  double UniformityCV = std::numeric_limits<double>::quiet_NaN();
  double UniformityP95OverMedian = std::numeric_limits<double>::quiet_NaN();
  double Chamfer = std::numeric_limits<double>::quiet_NaN();
  double BorderGrowth = std::numeric_limits<double>::quiet_NaN();
  vtkIdType NumberOfPieces = 0;
  vtkIdType NumberOfReferencePieces = 0;
  double Diagonal = std::numeric_limits<double>::quiet_NaN();

private:
  vtkPointCloudQuality(const vtkPointCloudQuality&) = delete;
  void operator=(const vtkPointCloudQuality&) = delete;

  // Forget the figures of the previous update (an error leaves them undefined, not stale).
  void ResetFigures();
};

#endif
