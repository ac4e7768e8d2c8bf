// eq. (9) γ, eq. (10) Ŝ(γ), and the least-squares fit of a1..a3.

#include <skidloc/kinematics/s_model.h>
#include <skidloc/kinematics/s_model_fit.h>

#include <gtest/gtest.h>

#include <random>

using namespace skidloc::kinematics;

TEST(Gamma, EqualSpeedsAndSlipsGiveZero)
{
	EXPECT_NEAR(gammaFromWheels(5, 5, 0, 0), 0.0, 1e-15);
	EXPECT_NEAR(gammaFromWheels(5, 5, 0.2, 0.2), 0.0, 1e-15);
}

TEST(Gamma, HandComputedKappaHalf)
{
	// κ_ω = ω_R/ω_L = 0.5, no slip: γ = (1 − 0.5)/(1 + 0.5) = 1/3.
	EXPECT_NEAR(gammaFromWheels(8, 4, 0, 0), 1.0 / 3.0, 1e-12);
	// With slips λ_L = 0.1, λ_R = −0.1: (0.9 − 1.1·0.5)/(0.9 + 1.1·0.5) = 0.35/1.45.
	EXPECT_NEAR(gammaFromWheels(8, 4, 0.1, -0.1), 0.35 / 1.45, 1e-12);
}

TEST(Gamma, BoundedForPositiveSpeedsAndBoundedSlip)
{
	std::mt19937 rng(7);
	std::uniform_real_distribution<double> w(0.01, 20), l(-1, 1);
	for (int i = 0; i < 20000; ++i)
	{
		const double g = gammaFromWheels(w(rng), w(rng), l(rng), l(rng));
		EXPECT_LE(std::abs(g), 1.0 + 1e-12);
	}
}

TEST(Gamma, MirrorSymmetry)
{
	EXPECT_NEAR(gammaFromWheels(7, 3, 0.1, -0.05), -gammaFromWheels(3, 7, -0.05, 0.1), 1e-12);
}

TEST(Gamma, DerivativesMatchNumeric)
{
	double dl, dr;
	const double wl = 7.0, wr = 3.0, ll = 0.1, lr = -0.05, h = 1e-6;
	gammaFromWheels(wl, wr, ll, lr, &dl, &dr);
	EXPECT_NEAR(
	    dl, (gammaFromWheels(wl + h, wr, ll, lr) - gammaFromWheels(wl - h, wr, ll, lr)) / (2 * h),
	    1e-8);
	EXPECT_NEAR(
	    dr, (gammaFromWheels(wl, wr + h, ll, lr) - gammaFromWheels(wl, wr - h, ll, lr)) / (2 * h),
	    1e-8);
}

TEST(Gamma, SpinInPlaceIsClamped)
{
	EXPECT_EQ(gammaFromWheels(5, -5, 0, 0), 1.0);
	EXPECT_EQ(gammaFromWheels(-5, 5, 0, 0), -1.0);
	EXPECT_EQ(gammaFromWheels(0, 0, 0, 0), 0.0);
}

TEST(SModel, PaperCoefficients)
{
	const SModel s;  // a1 = 2.148 cm, a2 = 0.249, a3 = 0.039
	// γ = 1/3: 2.148 / (0.249/3 + 0.039) = 17.6 cm.
	EXPECT_NEAR(s(1.0 / 3.0), 0.02148 / (0.083 + 0.039), 1e-12);
	EXPECT_NEAR(s(1.0 / 3.0), 0.176, 0.0005);
	EXPECT_NEAR(s(-1.0 / 3.0), s(1.0 / 3.0), 1e-15);  // uses |γ|
	EXPECT_NEAR(s(0.0), 0.02148 / 0.039, 1e-12);
	double d;
	s(0.5, &d);
	EXPECT_NEAR(d, (s(0.5 + 1e-6) - s(0.5 - 1e-6)) / 2e-6, 1e-6);
	s(-0.5, &d);
	EXPECT_NEAR(d, (s(-0.5 + 1e-6) - s(-0.5 - 1e-6)) / 2e-6, 1e-6);
}

TEST(SAnchors, TheCalibrationStartsFlatOnlyFromTheLawNobodyFitted)
{
	const SModel paper;  // S(0) = 55 cm, S(±1) = 7.46 cm
	const SModel fitted{0.02148, 0.036537, 0.276097};
	// A law to keep (fitted, or S not learned): its own anchors.
	for (const SModel& m : {paper, fitted})
	{
		const auto an = SAnchors::calibrationStart(m, true);
		EXPECT_DOUBLE_EQ(an.s0, m(0.0));
		EXPECT_DOUBLE_EQ(an.s1, m(1.0));
	}
	// The paper's law, learned: a constant S at its S(±1), flat at every γ.
	const auto flat = SAnchors::calibrationStart(paper, false);
	EXPECT_DOUBLE_EQ(flat.s0, paper(1.0));
	EXPECT_DOUBLE_EQ(flat.s1, paper(1.0));
	EXPECT_NEAR(flat(0.3), 0.0746, 1e-4);
	EXPECT_NEAR(flat(0.0), flat(0.8), 1e-15);
}

TEST(SModelFit, RecoversKnownCoefficientsFromNoisySamples)
{
	const SModel truth{0.02148, 0.249, 0.039};
	std::mt19937 rng(42);
	std::uniform_real_distribution<double> g(0.05, 0.9);
	std::normal_distribution<double> noise(0, 0.003);  // 3 mm on S
	std::vector<SSample> samples;
	for (int i = 0; i < 2000; ++i)
	{
		const double gamma = (i % 2 ? 1 : -1) * g(rng);
		samples.push_back({gamma, truth(gamma) + noise(rng)});
	}
	const SModelFit fit = fitSModel(samples);
	EXPECT_NEAR(fit.model.a1, truth.a1, 1e-15);  // the normalisation
	EXPECT_NEAR(fit.model.a2, truth.a2, 0.01);
	EXPECT_NEAR(fit.model.a3, truth.a3, 0.002);
	EXPECT_NEAR(fit.rms_residual, 0.003, 0.0003);  // the noise level, nothing more
	EXPECT_EQ(fit.samples_used, samples.size());
}

TEST(SModelFit, NormalisationOnlyScalesCoefficients)
{
	std::vector<SSample> samples;
	const SModel truth{0.02148, 0.249, 0.039};
	for (double g = 0.1; g < 0.9; g += 0.05) samples.push_back({g, truth(g)});
	const SModelFit a = fitSModel(samples, 0.02148), b = fitSModel(samples, 1.0);
	for (double g : {0.1, 0.4, 0.8}) EXPECT_NEAR(a.model(g), b.model(g), 1e-9);
	EXPECT_NEAR(b.model.a2 / b.model.a1, truth.a2 / truth.a1, 1e-6);
}

TEST(SModelFit, RejectsDegenerateInput)
{
	EXPECT_THROW(fitSModel({{0.1, 0.1}, {0.2, 0.1}}), std::invalid_argument);
	EXPECT_THROW(fitSModel({{0.3, 0.1}, {0.3, 0.12}, {-0.3, 0.11}}), std::invalid_argument);
	// Non-finite samples are ignored, not fatal.
	std::vector<SSample> s = {{0.1, 0.4}, {0.5, 0.15}, {0.9, 0.09}, {NAN, 0.1}, {0.3, INFINITY}};
	EXPECT_EQ(fitSModel(s).samples_used, 3u);
}
