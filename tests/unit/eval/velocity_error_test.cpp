// (23)–(24) on hand-made series.

#include <skidloc/eval/trajectory_metrics.h>
#include <skidloc/eval/velocity_error.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace skidloc::eval;

namespace
{
std::string tmp(const std::string& name)
{
	return (std::filesystem::temp_directory_path() /
	        ("skidloc_verr_" + std::to_string(::getpid()) + name))
	    .string();
}

/** n rows at 125 Hz; constant estimated yaw 0 and true yaw `dpsi`; gain G = g·I on x, y. */
void write(const std::string& states, const std::string& truth, int n, double dpsi, double g)
{
	std::ofstream s(states), t(truth);
	s << "t,yaw,v_x,v_y,a_x,a_y,dt,g_00,g_01,g_02,g_10,g_11,g_12,g_20,g_21,g_22\n";
	t << "t,yaw,v_x,v_y\n";
	for (int k = 0; k < n; ++k)
	{
		const double time = 100 + k * 0.008;
		s << time << ",0,0.5,0.0,0.0,0.8,0.008," << g << ",0,0,0," << g << ",0,0,0,0\n";
		t << time << "," << dpsi << ",0.5,0.0\n";
	}
}
}  // namespace

TEST(VelocityError, NoYawErrorPredictsNoVelocityError)
{
	write(tmp("s0.csv"), tmp("t0.csv"), 200, 0.0, 0.05);
	const auto v = predictVelocityErrors(tmp("s0.csv"), tmp("t0.csv"));
	ASSERT_EQ(v.t.size(), 200u);
	for (std::size_t i = 0; i < v.t.size(); ++i)
	{
		EXPECT_EQ(v.pred_x[i], 0.0);
		EXPECT_EQ(v.pred_y[i], 0.0);
	}
	EXPECT_EQ(v.real.rmse, 0.0);
}

TEST(VelocityError, OpenLoopGrowthOfEq23)
{
	// G = 0 (no correction): e_x grows by ΔT a_By Δψ per step, (23); e_y stays 0 (a_Bx = 0).
	write(tmp("s1.csv"), tmp("t1.csv"), 100, 0.01, 0.0);
	const auto v = predictVelocityErrors(tmp("s1.csv"), tmp("t1.csv"));
	EXPECT_NEAR(v.pred_x.back(), 100 * 0.008 * 0.8 * 0.01, 1e-12);
	EXPECT_NEAR(v.pred_y.back(), 0.0, 1e-15);
}

TEST(VelocityError, CorrectionOfEq24)
{
	// G = g I, one step from zero: e = −G [v_By, −v_Bx, 0] Δψ + (I − G)(ΔT a Δψ terms).
	write(tmp("s2.csv"), tmp("t2.csv"), 1, 0.02, 0.1);
	const auto v = predictVelocityErrors(tmp("s2.csv"), tmp("t2.csv"));
	const double ex_prior = 0.008 * 0.8 * 0.02;
	EXPECT_NEAR(v.pred_x[0], 0.9 * ex_prior - 0.1 * 0.0 * 0.02, 1e-12);
	EXPECT_NEAR(v.pred_y[0], -0.1 * (-0.5) * 0.02, 1e-12);
}
