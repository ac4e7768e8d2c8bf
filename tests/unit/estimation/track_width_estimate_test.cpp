// TrackWidthEstimate: the effective track width from the gyro and the wheels (issue 16).

#include <skidloc/estimation/track_width_estimate.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using skidloc::estimation::TrackWidthEstimate;

TEST(TrackWidthEstimate, FindsTheWidthThatMakesTheWheelsGiveTheGyrosRate)
{
	// Steady turns of a robot whose W_e is 0.58 m (1.45 W): d = W_e ψ̇ with 10 % scatter.
	// From the prior W = 0.4 m (σ 50 %) it converges, and σ shrinks as √(2τ/T), the error of
	// the mean of a deviation correlated over τ: 30 s of turning, τ = 1 s, spread 10 % give
	// 2.6 %.
	TrackWidthEstimate::Parameters p;
	TrackWidthEstimate w(0.4, p);
	EXPECT_NEAR(w.stddev(), 0.2, 1e-12);
	std::mt19937 rng(7);
	std::normal_distribution<double> n(0.0, 1.0);
	const double dt = 0.008, truth = 0.58;
	double noise = 0;  // correlated over about 1 s, as a turn's W_e is
	for (int k = 0; k < 3750; ++k)
	{
		const double rate = (k / 625) % 2 ? 0.8 : -0.5;
		noise = 0.992 * noise + std::sqrt(1 - 0.992 * 0.992) * 0.1 * n(rng);
		w.predict(dt);
		w.update(truth * (1 + noise) * rate, rate, dt);
	}
	EXPECT_EQ(w.samples(), 3750u);
	EXPECT_NEAR(w.value(), truth, 0.05 * truth);
	EXPECT_NEAR(w.stddev() / w.value(), 0.1 * std::sqrt(2.0 / 30.0), 0.004);
	// The error is within its σ's reach: the covariance means what it says.
	EXPECT_LT(std::abs(w.value() - truth), 3 * w.stddev());
}

TEST(TrackWidthEstimate, KeepsThePriorWithoutTurningAndDriftsSlowly)
{
	TrackWidthEstimate w(0.4, {});
	w.update(0.0, 0.0, 0.008);  // no yaw rate: nothing to learn
	w.update(std::nan(""), 0.5, 0.008);
	EXPECT_EQ(w.samples(), 0u);
	EXPECT_EQ(w.value(), 0.4);
	const double before = w.stddev();
	w.predict(100.0);
	// Random walk 1e-3/√s relative: 100 s add (0.4 · 0.01)² to the variance.
	EXPECT_NEAR(w.stddev() * w.stddev(), before * before + std::pow(0.004, 2), 1e-12);
}
