// Percentiles by linear interpolation between order statistics, and the run summaries.

#include <skidloc/eval/sample_summary.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

using namespace skidloc::eval;

TEST(Percentile, InterpolatesBetweenOrderStatistics)
{
	// Sorted 1, 2, 3, 4, 10 (given unsorted): h = (n − 1) p.
	const std::vector<double> x = {4, 1, 10, 3, 2};
	EXPECT_DOUBLE_EQ(percentile(x, 0.0), 1.0);
	EXPECT_DOUBLE_EQ(percentile(x, 0.5), 3.0);   // h = 2
	EXPECT_DOUBLE_EQ(percentile(x, 0.9), 7.6);   // h = 3.6: 4 + 0.6 (10 − 4)
	EXPECT_DOUBLE_EQ(percentile(x, 0.25), 2.0);  // h = 1
	EXPECT_DOUBLE_EQ(percentile(x, 1.0), 10.0);
	// Even count: the median halfway between the middle two (numpy: 2.5).
	EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4}, 0.5), 2.5);
	// numpy.percentile([1, 2, 3, 4], 90) = 3.7
	EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4}, 0.9), 3.7);
	EXPECT_DOUBLE_EQ(percentile({5}, 0.9), 5.0);
	EXPECT_TRUE(std::isnan(percentile({}, 0.5)));
	EXPECT_THROW(percentile(x, 1.5), std::invalid_argument);
	EXPECT_THROW(percentile(x, -0.1), std::invalid_argument);
}

TEST(Percentile, SummaryLeavesOutNonFiniteValues)
{
	const double nan = std::numeric_limits<double>::quiet_NaN();
	const auto s = SampleSummary::of({2, nan, 1, 3, std::numeric_limits<double>::infinity(), 10});
	EXPECT_EQ(s.n, 4u);
	EXPECT_DOUBLE_EQ(s.median, 2.5);
	EXPECT_DOUBLE_EQ(s.p90, 7.9);  // h = 2.7: 3 + 0.7 (10 − 3)
	EXPECT_DOUBLE_EQ(s.mean, 4.0);
	const auto none = SampleSummary::of({nan});
	EXPECT_EQ(none.n, 0u);
	EXPECT_TRUE(std::isnan(none.median) && std::isnan(none.p90) && std::isnan(none.mean));
}
