#include <skidloc/eval/sample_summary.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace skidloc::eval
{
double percentile(std::vector<double> x, double p)
{
	if (!(p >= 0 && p <= 1))
		throw std::invalid_argument("percentile: p must lie in [0, 1], got " + std::to_string(p));
	if (x.empty()) return std::numeric_limits<double>::quiet_NaN();
	std::sort(x.begin(), x.end());
	const double h = (x.size() - 1) * p;
	const std::size_t i = static_cast<std::size_t>(std::floor(h));
	if (i + 1 >= x.size()) return x.back();
	return x[i] + (h - i) * (x[i + 1] - x[i]);
}

SampleSummary SampleSummary::of(const std::vector<double>& values)
{
	std::vector<double> x;
	std::copy_if(values.begin(), values.end(), std::back_inserter(x),
	             [](double v) { return std::isfinite(v); });
	SampleSummary s;
	s.n = x.size();
	s.median = percentile(x, 0.5);
	s.p90 = percentile(x, 0.9);
	s.mean = x.empty() ? std::numeric_limits<double>::quiet_NaN()
	                   : std::accumulate(x.begin(), x.end(), 0.0) / x.size();
	return s;
}
}  // namespace skidloc::eval
