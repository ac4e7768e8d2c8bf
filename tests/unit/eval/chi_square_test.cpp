// The χ² quantiles of consistency.h against printed tables, and the incomplete gamma function
// they come from against closed forms.

#include <skidloc/eval/chi_square.h>

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace skidloc::eval;

TEST(ChiSquare, QuantilesMatchTables)
{
	// Two-sided 95 % points as printed in χ² tables, to 4 significant digits: within half a
	// unit of the last digit.
	struct Row
	{
		double dof, p, x;
	};
	for (const auto& r : {Row{3, 0.025, 0.2158}, Row{3, 0.975, 9.348}, Row{60, 0.025, 40.48},
	                      Row{60, 0.975, 83.30}, Row{30, 0.025, 16.79}, Row{30, 0.975, 46.98}})
	{
		const double half_unit = 0.5e-3 * std::pow(10.0, std::floor(std::log10(r.x)));
		EXPECT_NEAR(chiSquareQuantile(r.dof, r.p), r.x, half_unit)
		    << "dof " << r.dof << ", p " << r.p;
	}
	// Closed forms: χ²(2) has the CDF 1 − e^{−x/2}, so its median is 2 ln 2; χ²(1) is the
	// square of a standard normal, so its 0.95 point is 1.959964² (z of 0.975).
	EXPECT_NEAR(chiSquareQuantile(2, 0.5), 2 * std::log(2.0), 1e-10);
	EXPECT_NEAR(chiSquareQuantile(1, 0.95), 1.959963985 * 1.959963985, 1e-8);
}

TEST(ChiSquare, IncompleteGammaAgainstClosedForms)
{
	// P(1, x) = 1 − e^{−x}; P(1/2, x) = erf(√x); both branches (x < a + 1 and x ≥ a + 1).
	for (double x : {0.01, 0.3, 1.0, 1.9, 2.5, 7.0, 30.0})
	{
		EXPECT_NEAR(regularizedLowerGamma(1.0, x), 1.0 - std::exp(-x), 1e-13) << x;
		EXPECT_NEAR(regularizedLowerGamma(0.5, x), std::erf(std::sqrt(x)), 1e-13) << x;
	}
	// χ²(2) has the CDF 1 − e^{−x/2}; large degrees of freedom go through the continued
	// fraction near the mean: the median of χ²(k) is about k (1 − 2/(9k))³.
	EXPECT_NEAR(chiSquareCdf(2, 3.0), 1.0 - std::exp(-1.5), 1e-13);
	EXPECT_NEAR(chiSquareCdf(600, 600 * std::pow(1 - 2.0 / 5400, 3)), 0.5, 1e-3);
	EXPECT_EQ(chiSquareCdf(3, 0.0), 0.0);
	EXPECT_EQ(chiSquareCdf(3, -1.0), 0.0);
}

TEST(ChiSquare, QuantileInvertsTheCdf)
{
	for (double dof : {1.0, 3.0, 7.5, 60.0, 600.0})
		for (double p : {0.001, 0.025, 0.5, 0.975, 0.999})
			EXPECT_NEAR(chiSquareCdf(dof, chiSquareQuantile(dof, p)), p, 1e-10) << dof << " " << p;
}

TEST(ChiSquare, RejectsBadArguments)
{
	EXPECT_THROW(regularizedLowerGamma(0.0, 1.0), std::invalid_argument);
	EXPECT_THROW(regularizedLowerGamma(1.0, -1.0), std::invalid_argument);
	EXPECT_THROW(regularizedLowerGamma(1.0, std::nan("")), std::invalid_argument);
	EXPECT_THROW(chiSquareQuantile(3, 0.0), std::invalid_argument);
	EXPECT_THROW(chiSquareQuantile(3, 1.0), std::invalid_argument);
	EXPECT_THROW(chiSquareQuantile(0, 0.5), std::invalid_argument);
}
