#pragma once
// Order statistics of a set of numbers (one value per run): percentiles by linear
// interpolation between order statistics, and the summary `eval --runs` prints.

#include <cstddef>
#include <vector>

namespace skidloc::eval
{
/** The p-quantile (p in [0, 1]) by linear interpolation between the order statistics
 *  x_(1) ≤ … ≤ x_(n): with h = (n − 1) p, x_(⌊h⌋+1) + (h − ⌊h⌋)(x_(⌊h⌋+2) − x_(⌊h⌋+1))
 *  (Hyndman & Fan's type 7, numpy's and R's default). NaN for an empty set; throws
 *  std::invalid_argument for p outside [0, 1]. */
double percentile(std::vector<double> x, double p);

struct SampleSummary
{
	std::size_t n = 0;                     ///< finite values summarised
	double median = 0, p90 = 0, mean = 0;  ///< NaN when n = 0

	/** Of the finite values of `x` (NaN and ±inf are left out). */
	static SampleSummary of(const std::vector<double>& x);
};
}  // namespace skidloc::eval
