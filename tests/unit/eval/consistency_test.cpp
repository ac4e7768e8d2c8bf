// The NEES of consistency.h on hand examples and on synthetic runs whose errors are drawn from
// a known covariance: consistent ones pass Bar-Shalom's tests, over- and underconfident ones
// fail them.

#include <skidloc/eval/chi_square.h>
#include <skidloc/eval/consistency.h>
#include <skidloc/eval/pose_error.h>
#include <skidloc/io/csv_table.h>

#include <gtest/gtest.h>

#include <unistd.h>
#include <Eigen/Cholesky>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

using namespace skidloc::eval;

namespace
{
/** A covariance of (x, y, yaw) with correlations, like a filter's after a turn. */
Eigen::Matrix3d stated()
{
	Eigen::Matrix3d P;
	P << 0.04, 0.018, 0.002,  //
	    0.018, 0.02, -0.001,  //
	    0.002, -0.001, 0.0009;
	return P;
}

/** A run of K samples, 8 ms apart, whose errors have covariance `truth_cov` and are correlated
 *  in time like a filter's (AR(1) with coefficient `a`); the run states `P_stated`. */
std::vector<PoseError> syntheticRun(std::mt19937& rng, std::size_t K,
                                    const Eigen::Matrix3d& truth_cov,
                                    const Eigen::Matrix3d& P_stated, double a)
{
	std::normal_distribution<double> n;
	const Eigen::Matrix3d L = truth_cov.llt().matrixL();
	const auto draw = [&] { return Eigen::Vector3d(n(rng), n(rng), n(rng)); };
	std::vector<PoseError> run;
	Eigen::Vector3d e = L * draw();
	for (std::size_t k = 0; k < K; ++k)
	{
		if (k) e = a * e + std::sqrt(1 - a * a) * (L * draw());  // stationary: cov L Lᵀ
		run.push_back({1.7e9 + 0.008 * k, e, P_stated});
	}
	return run;
}

std::string tmpFile(const std::string& name, const std::string& text)
{
	const auto p = std::filesystem::temp_directory_path() /
	               ("skidloc_nees_" + std::to_string(::getpid()) + "_" + name);
	std::ofstream(p) << text;
	return p.string();
}
}  // namespace

TEST(Nees, HandExamples)
{
	Eigen::Matrix3d P = Eigen::Vector3d(4, 1, 0.01).asDiagonal();
	const auto s = NeesSeries::of({{0, Eigen::Vector3d(2, 1, 0.1), P}});
	ASSERT_EQ(s.nees.size(), 1u);
	EXPECT_NEAR(s.nees[0], 3.0, 1e-12);
	EXPECT_NEAR(s.ratio_x[0], 1.0, 1e-12);
	EXPECT_NEAR(s.ratio_yaw[0], 1.0, 1e-12);
	// The correlation counts: e along the correlated direction of P = [1 .9; .9 1] gives
	// eᵀ P⁻¹ e = 2 / 1.9, not the 2 of the diagonal alone.
	P << 1, 0.9, 0, 0.9, 1, 0, 0, 0, 1;
	EXPECT_NEAR(NeesSeries::of({{0, Eigen::Vector3d(1, 1, 0), P}}).nees[0], 2 / 1.9, 1e-12);
	// Not positive definite, or not finite: skipped and counted.
	Eigen::Matrix3d bad = Eigen::Matrix3d::Identity();
	bad(2, 2) = -1e-6;
	Eigen::Matrix3d nan = Eigen::Matrix3d::Identity();
	nan(0, 1) = nan(1, 0) = std::nan("");
	const auto skipped = NeesSeries::of({{0, Eigen::Vector3d::Ones(), bad},
	                                     {1, Eigen::Vector3d::Ones(), nan},
	                                     {2, Eigen::Vector3d::Ones(), Eigen::Matrix3d::Zero()},
	                                     {3, Eigen::Vector3d::Ones(), P}});
	EXPECT_EQ(skipped.skipped, 3u);
	EXPECT_EQ(skipped.nees.size(), 1u);
	EXPECT_TRUE(std::isnan(NeesStats::of(NeesSeries{}).mean));
}

TEST(Nees, ConsistentRunAveragesThreeInsideItsBand)
{
	// Independent samples (a = 0): the time average of K samples, times K, is χ²(3K).
	std::mt19937 rng(42);
	const std::size_t K = 4000;
	const auto st = NeesStats::of(NeesSeries::of(syntheticRun(rng, K, stated(), stated(), 0.0)));
	EXPECT_EQ(st.samples, K);
	EXPECT_GE(st.mean, chiSquareQuantile(3 * K, 0.025) / K);
	EXPECT_LE(st.mean, chiSquareQuantile(3 * K, 0.975) / K);
	EXPECT_NEAR(st.inside_band, 0.95, 0.015);
	for (double m : {st.mean_x, st.mean_y, st.mean_yaw}) EXPECT_NEAR(m, 1.0, 0.1);
	EXPECT_NEAR(st.band_low, 0.2158, 1e-4);
	EXPECT_NEAR(st.band_high, 9.348, 1e-3);
	// Overconfident: the errors are twice as large as stated (variances 4×).
	const auto over =
	    NeesStats::of(NeesSeries::of(syntheticRun(rng, K, 4 * stated(), stated(), 0.0)));
	EXPECT_GT(over.mean, chiSquareQuantile(3 * K, 0.975) / K);
	EXPECT_LT(over.inside_band, 0.8);
}

TEST(Nees, MultiRunTestPassesConsistentAndFailsOverconfidentRuns)
{
	std::mt19937 rng(7);
	const std::size_t N = 20, K = 600;
	const auto runs = [&](const Eigen::Matrix3d& truth_cov)
	{
		std::vector<NeesSeries> r;
		for (std::size_t i = 0; i < N; ++i)
			r.push_back(NeesSeries::of(syntheticRun(rng, K, truth_cov, stated(), 0.9)));
		return r;
	};
	const auto ok = MultiRunNees::of(runs(stated()));
	EXPECT_EQ(ok.runs, N);
	EXPECT_EQ(ok.times, K);
	EXPECT_NEAR(ok.band_low, 40.48 / 20, 1e-3);  // χ²_60(0.025) / 20
	EXPECT_NEAR(ok.band_high, 83.30 / 20, 1e-3);
	EXPECT_TRUE(ok.inside) << ok.mean;
	EXPECT_NEAR(ok.inside_share, 0.95, 0.05);
	const auto over = MultiRunNees::of(runs(2 * stated()));  // errors √2 × the stated σ
	EXPECT_FALSE(over.inside) << over.mean;
	EXPECT_GT(over.mean, over.band_high);
	const auto under = MultiRunNees::of(runs(0.25 * stated()));  // covariance 4× too large
	EXPECT_FALSE(under.inside) << under.mean;
	EXPECT_LT(under.mean, under.band_low);
}

TEST(Nees, MultiRunTestNeedsSharedTimes)
{
	std::mt19937 rng(1);
	auto a = NeesSeries::of(syntheticRun(rng, 100, stated(), stated(), 0.0));
	auto b = a;
	for (double& t : b.t) t += 10.0;  // no common time
	EXPECT_THROW(MultiRunNees::of({a, b}), std::invalid_argument);
	EXPECT_THROW(MultiRunNees::of({}), std::invalid_argument);
	// Samples within 1 ms are the same time.
	for (double& t : b.t) t -= 10.0 - 4e-4;
	EXPECT_EQ(MultiRunNees::of({a, b}).times, 100u);
}

TEST(Nees, PoseErrorsInTheFrameOfTheFirstTruthPose)
{
	// The truth starts at (1, 2) heading +y; the estimate starts at its origin heading +x.
	const auto truth = tmpFile("truth.csv",
	                           "t,x,y,yaw\n"
	                           "100.000,1,2,1.5707963267948966\n"
	                           "100.008,1,3,1.6707963267948966\n");
	const auto states = tmpFile("states.csv",
	                            "t,x,y,yaw,var_x,var_y,var_yaw,cov_xy,cov_x_yaw,cov_y_yaw\n"
	                            "100.0004,0,0,0,1,1,1,0,0,0\n"
	                            "100.008,0.9,0.05,6.333185307179586,0.01,0.04,0.0025,0,0,0\n"
	                            "100.5,0,0,0,1,1,1,0,0,0\n");  // no truth row at this time
	const auto errors =
	    poseErrors(skidloc::io::CsvTable::read(states), skidloc::io::CsvTable::read(truth));
	ASSERT_EQ(errors.size(), 2u);
	// Truth in the estimate's frame: (1, 0), yaw 0.1; the estimate's yaw is 0.05 + 2π.
	EXPECT_NEAR(errors[1].e.x(), 0.1, 1e-9);
	EXPECT_NEAR(errors[1].e.y(), -0.05, 1e-9);
	EXPECT_NEAR(errors[1].e.z(), 0.05, 1e-9);
	EXPECT_DOUBLE_EQ(errors[1].P(1, 1), 0.04);
	EXPECT_NEAR(NeesSeries::of(errors).nees[1], 1.0 + 0.0625 + 1.0, 1e-9);
	// Without the covariance columns: P unknown, so no NEES sample.
	const auto bare = tmpFile("bare.csv", "t,x,y,yaw\n100.008,0.9,0.05,0.1\n");
	const auto e2 =
	    poseErrors(skidloc::io::CsvTable::read(bare), skidloc::io::CsvTable::read(truth));
	ASSERT_EQ(e2.size(), 1u);
	EXPECT_FALSE(hasPoseCovariance(skidloc::io::CsvTable::read(bare)));
	EXPECT_EQ(NeesSeries::of(e2).skipped, 1u);
}
