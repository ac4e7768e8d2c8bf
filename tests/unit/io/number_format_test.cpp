// The fast number formatting of the output files agrees with printf.

#include <skidloc/io/number_format.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

using skidloc::io::appendFixed;

TEST(NumberFormat, FixedMatchesPrintf)
{
	std::mt19937 rng(5);
	std::uniform_real_distribution<double> u(-2000, 2000);
	for (int i = 0; i < 20000; ++i)
	{
		const double v = i < 10000 ? u(rng) : u(rng) * 1e-6 * (i % 7);
		for (int p : {0, 3, 5, 6, 9})
		{
			std::string s;
			appendFixed(s, v, p);
			char ref[64];
			std::snprintf(ref, sizeof(ref), "%.*f", p, v);
			std::string r = ref;
			if (r == "-0" ||
			    (r.rfind("-0.", 0) == 0 && r.find_first_not_of("-0.") == std::string::npos))
				r = r.substr(1);  // printf keeps the sign of a negative zero; we drop it
			// The same text, but where v is (nearly) half-way between two outputs: printf rounds
			// the exact binary value, we round the scaled one, one unit apart at most.
			const double scaled = std::abs(v) * std::pow(10.0, p);
			const bool near_half = std::abs(scaled - std::floor(scaled) - 0.5) < 1e-6;
			if (near_half)
				EXPECT_NEAR(std::stod(s), std::stod(r), std::pow(10.0, -p) * 1.01) << v;
			else
				EXPECT_EQ(s, r) << v << " p=" << p;
		}
	}
}

TEST(NumberFormat, SpecialValues)
{
	std::string s;
	appendFixed(s, std::nan(""), 3);
	s += ' ';
	appendFixed(s, -INFINITY, 3);
	s += ' ';
	appendFixed(s, 1e30, 2);
	s += ' ';
	appendFixed(s, -0.0004, 3);
	s += ' ';
	appendFixed(s, 1700000031.25, 6);
	EXPECT_EQ(s, "nan -inf 1000000000000000019884624838656.00 0.000 1700000031.250000");

	// The longest outputs fit writeFixed's bound.
	for (double v : {-1.7976931348623157e308, 4.9e-324})
	{
		std::string big;
		appendFixed(big, v, 9);
		char ref[400];
		std::snprintf(ref, sizeof(ref), "%.9f", v);
		EXPECT_EQ(big, ref);
		EXPECT_LE(big.size(), skidloc::io::kMaxNumberChars);
	}
}

TEST(NumberFormat, ScientificMatchesPrintf)
{
	std::mt19937 rng(11);
	std::uniform_real_distribution<double> m(-9.99, 9.99);
	std::uniform_int_distribution<int> e(-30, 30);  // both sides of the fast path's ±21
	for (int i = 0; i < 20000; ++i)
	{
		const double v = m(rng) * std::pow(10.0, e(rng));
		for (int p : {2, 4, 5})
		{
			std::string s;
			skidloc::io::appendScientific(s, v, p);
			char ref[64];
			std::snprintf(ref, sizeof(ref), "%.*e", p, v);
			// The same text, but where v is (nearly) half-way between two outputs.
			const double scaled =
			    std::abs(v) / std::pow(10.0, std::floor(std::log10(std::abs(v))) - p);
			if (std::abs(scaled - std::floor(scaled) - 0.5) < 1e-6)
				EXPECT_NEAR(std::stod(s), std::stod(ref), std::abs(v) * std::pow(10.0, -p) * 1.01)
				    << s << " vs " << ref;
			else
				EXPECT_EQ(s, ref) << v;
		}
	}
	std::string z;
	for (double v : {0.0, 1.0, 10.0, 1e-21, 9.99996, -9.99996e-5, 1e21, 0.1})
		skidloc::io::appendScientific(z, v, 4), z += ' ';
	EXPECT_EQ(z,
	          "0.0000e+00 1.0000e+00 1.0000e+01 1.0000e-21 1.0000e+01 -1.0000e-04 1.0000e+21 "
	          "1.0000e-01 ");
}
