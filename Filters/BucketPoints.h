// The glue between vtkStaticPointLocator and Kernels/BucketedPoints.h: points sorted by the
// buckets of a locator built on them, for the kernels' bucket walks (WLOP, the repulsion, the
// up-sampling). Private to the module.
#ifndef BucketPoints_h
#define BucketPoints_h

#include "Kernels/BucketedPoints.h"

#include <vector>

namespace pcc
{

/**
 * The points `xyz` (xyz triples; the vector is wrapped, not copied, while the locator is built)
 * sorted into the buckets of a vtkStaticPointLocator with buckets of about `size` (at most 4 per
 * point, or per 1000 points for small sets), ids sorted within each bucket so that the order does
 * not depend on the locator's sort: the sorted index of a point is then a function of the data
 * only, and a walk visits the points within a ball in increasing sorted index.
 */
BucketedPoints BucketPoints(std::vector<double>& xyz, double size);

} // namespace pcc

#endif
