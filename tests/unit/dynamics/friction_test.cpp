// eq. (25): the two-region μ–λ model.

#include <skidloc/dynamics/friction.h>

#include <gtest/gtest.h>

using skidloc::dynamics::FrictionCurve;

TEST(Friction, HandComputedValues)
{
	const FrictionCurve f{8.0, 0.1, 0.7};
	EXPECT_NEAR(f.mu(0.0), 0.0, 1e-15);
	EXPECT_NEAR(f.mu(0.05), 0.4, 1e-12);  // stable region: μ = Kλ
	EXPECT_NEAR(f.mu(0.1), 0.8, 1e-12);   // the peak K λ_m
	EXPECT_NEAR(f.muMax(), 0.8, 1e-12);
	EXPECT_NEAR(f.mu(1.0), 0.7 * 0.8, 1e-12);  // α μ_max at full slip
	// Unstable region is linear between (λ_m, Kλ_m) and (1, αKλ_m): at λ = 0.55, halfway.
	EXPECT_NEAR(f.mu(0.55), 0.5 * (0.8 + 0.56), 1e-12);
	EXPECT_NEAR(f.mu(3.0), f.mu(1.0), 1e-12);  // held beyond |λ| = 1
}

TEST(Friction, SigmasOfEq25)
{
	const FrictionCurve f{8.0, 0.1, 0.7};
	EXPECT_EQ(f.sigma1(0.05), 0.0);
	EXPECT_EQ(f.sigma2(0.05), 1.0);
	EXPECT_NEAR(f.sigma1(0.5), (1 - 0.07) / 0.9 * 0.1, 1e-12);
	EXPECT_NEAR(f.sigma2(0.5), -(0.3) / 0.9 * 0.1, 1e-12);
}

TEST(Friction, ContinuousAtLambdaMAndOdd)
{
	for (const FrictionCurve f :
	     {FrictionCurve{8, 0.1, 0.7}, FrictionCurve{3, 0.12, 0.5}, FrictionCurve{5, 0.2, 0.0}})
	{
		const double l = f.lambda_m;
		EXPECT_NEAR(f.mu(l - 1e-9), f.mu(l + 1e-9), 1e-7);
		EXPECT_NEAR(f.mu(l), f.muMax(), 1e-12);
		for (double x : {0.03, 0.1, 0.4, 0.9}) EXPECT_NEAR(f.mu(-x), -f.mu(x), 1e-15);
		// The peak is the maximum.
		for (double x = 0; x <= 1.0; x += 0.01) EXPECT_LE(f.mu(x), f.muMax() + 1e-12);
	}
}
