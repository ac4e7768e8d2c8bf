// (23)–(24) on hand-made series: the sign of the yaw term, the turning body frame, the
// correction step, and the forms of the prediction (docs/equations.md).

#include <skidloc/eval/trajectory_metrics.h>
#include <skidloc/eval/velocity_error.h>

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <fstream>

using namespace skidloc::eval;

namespace
{
constexpr double kDt = 0.008;  // 125 Hz

std::string tmp(const std::string& name)
{
	return (std::filesystem::temp_directory_path() /
	        ("skidloc_verr_" + std::to_string(::getpid()) + name))
	    .string();
}

Eigen::Matrix2d rot(double a)
{
	Eigen::Matrix2d R;
	R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
	return R;
}

/** One time step: the estimate (states.csv) and the truth (truth.csv). */
struct Step
{
	double yaw_est = 0, yaw_true = 0, yaw_rate = 0;
	Eigen::Vector2d v_est = Eigen::Vector2d::Zero(), v_true = Eigen::Vector2d::Zero();  // in B
	Eigen::Vector2d accel = Eigen::Vector2d::Zero();  ///< a_B the filter used [m/s²]
	Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
};

/** Writes the two CSV files under `name` and runs the prediction. */
VelocityErrorSeries run(const std::string& name, const std::vector<Step>& steps,
                        const VelocityErrorModel& m, VelocityErrorFrame frame)
{
	std::ofstream s(tmp(name + ".s.csv")), t(tmp(name + ".t.csv"));
	s.precision(17);
	t.precision(17);
	s << "t,yaw,v_x,v_y,yaw_rate,a_x,a_y,dt,g_00,g_01,g_02,g_10,g_11,g_12,g_20,g_21,g_22\n";
	t << "t,yaw,v_x,v_y\n";
	for (std::size_t k = 0; k < steps.size(); ++k)
	{
		const Step& st = steps[k];
		const double time = 100 + k * kDt;
		s << time << "," << st.yaw_est << "," << st.v_est.x() << "," << st.v_est.y() << ","
		  << st.yaw_rate << "," << st.accel.x() << "," << st.accel.y() << ","
		  << (k ? kDt : 0.0);  // the first step has no interval, as in states.csv
		for (int i = 0; i < 9; ++i) s << "," << st.G(i / 3, i % 3);
		s << "\n";
		t << time << "," << st.yaw_true << "," << st.v_true.x() << "," << st.v_true.y() << "\n";
	}
	s.close();
	t.close();
	return predictVelocityErrors(tmp(name + ".s.csv"), tmp(name + ".t.csv"), m, frame);
}

/** A filter without corrections (G = 0) integrating a constant body specific force `a` with
 *  Euler steps like SlipAwareEKF's (13), with yaw ψ̂ = ωt; the truth integrates the same
 *  force with yaw ψ̂ + Δψ. Velocities start at zero. */
std::vector<Step> openLoop(int n, double dpsi, double omega, const Eigen::Vector2d& a)
{
	std::vector<Step> steps(n);
	Eigen::Vector2d V_est = Eigen::Vector2d::Zero(), V_true = Eigen::Vector2d::Zero();
	for (int k = 0; k < n; ++k)
	{
		Step& s = steps[k];
		s.yaw_est = omega * k * kDt;
		s.yaw_true = s.yaw_est + dpsi;
		s.yaw_rate = omega;
		s.accel = a;
		if (k)  // step k integrates the sample of k − 1 at the attitude of k − 1
		{
			V_est += kDt * rot(steps[k - 1].yaw_est) * a;
			V_true += kDt * rot(steps[k - 1].yaw_true) * a;
		}
		s.v_est = rot(-s.yaw_est) * V_est;
		s.v_true = rot(-s.yaw_true) * V_true;
	}
	return steps;
}

VelocityErrorModel printedWith(const std::string& list)
{
	return VelocityErrorModel::parse("printed+" + list);
}
}  // namespace

TEST(VelocityError, NoYawErrorPredictsNoVelocityError)
{
	for (const auto& m : {VelocityErrorModel{}, VelocityErrorModel::printed()})
	{
		auto steps = openLoop(200, 0.0, 0.0, {0.0, 0.8});
		for (auto& s : steps) s.G.diagonal() << 0.05, 0.05, 0;
		const auto v = run("zero", steps, m, VelocityErrorFrame::inertial);
		ASSERT_EQ(v.t.size(), 200u);
		for (std::size_t i = 0; i < v.t.size(); ++i)
		{
			EXPECT_EQ(v.pred_x[i], 0.0);
			EXPECT_EQ(v.pred_y[i], 0.0);
		}
		EXPECT_EQ(v.real.rmse, 0.0);
	}
}

TEST(VelocityError, HandExampleFixesTheSignOfEq23)
{
	// True yaw Δψ > 0, estimated 0, body specific force (0, a_y): the true inertial
	// acceleration is (−a_y sin Δψ, a_y cos Δψ) ≈ (−a_y Δψ, a_y) against the estimated
	// (0, a_y), so the error e_x = V_x − V̂_x decreases at a_y Δψ.
	const double dpsi = 0.01, ay = 0.8;
	const int n = 100;
	const auto steps = openLoop(n, dpsi, 0.0, {0.0, ay});
	const double t = (n - 1) * kDt;  // the last row has integrated n − 1 steps
	const auto derived = run("sign_d", steps, {}, VelocityErrorFrame::inertial);
	EXPECT_LT(derived.real_x.back(), 0.0);
	EXPECT_NEAR(derived.real_x.back(), -ay * std::sin(dpsi) * t, 1e-12);
	EXPECT_NEAR(derived.pred_x.back(), derived.real_x.back(), 1e-12);
	EXPECT_NEAR(derived.pred_y.back(), derived.real_y.back(), 1e-12);

	// The first-order form with the derived sign: −ΔT a_y Δψ per step.
	const auto plus = run("sign_p", steps, printedWith("sign"), VelocityErrorFrame::inertial);
	EXPECT_NEAR(plus.pred_x.back(), -ay * dpsi * t, 1e-12);
	EXPECT_NEAR(plus.pred_y.back(), 0.0, 1e-15);
	// As printed, the prediction has the opposite sign of the real error.
	const auto printed =
	    run("sign_m", steps, VelocityErrorModel::printed(), VelocityErrorFrame::inertial);
	EXPECT_NEAR(printed.pred_x.back(), ay * dpsi * t, 1e-12);
	EXPECT_LT(printed.correlation_x, -0.99);
	EXPECT_GT(derived.correlation_x, 0.99);
}

TEST(VelocityError, TheBodyFrameTurnsWithTheRobot)
{
	// Turning at 0.5 rad/s for 10 s with a constant yaw error: e_V grows in the world, and
	// its body-frame components turn through 5 rad. The derived form keeps the rotation term
	// −ΔT ψ̇ ẑ × e_v and reproduces the real error; dropping it, as (23) does, does not.
	const auto steps = openLoop(1251, 0.05, 0.5, {0.3, 0.5});
	const auto derived = run("turn_d", steps, {}, VelocityErrorFrame::inertial);
	const auto norot =
	    run("turn_n", steps, printedWith("sign,exact,pre_update"), VelocityErrorFrame::inertial);
	EXPECT_GT(derived.real.rmse, 0.02);
	EXPECT_LT(derived.difference.max, 1e-12);
	EXPECT_GT(norot.difference.rmse, 0.5 * derived.real.rmse);
}

TEST(VelocityError, AFullGainUpdateLeavesNoBodyFrameError)
{
	// (24): the innovation of the body-velocity pseudo-measurements is e_v + H_Θ e_Θ with
	// H_Θ e_Θ = (I − R(Δψ)) v̂_B ≈ Δψ (v_By, −v_Bx, 0). A gain of I on v_Bx and v_By makes
	// the estimated body velocity equal the true one, and leaves the inertial error
	// C_B0ᵀ e_V = (I − R(−Δψ)) v_B that the yaw error alone implies.
	std::vector<Step> steps(3);
	for (auto& s : steps)
	{
		s.yaw_true = 0.02;
		s.v_est = s.v_true = {0.5, 0.1};
		s.G.diagonal() << 1, 1, 0;
	}
	for (const auto frame : {VelocityErrorFrame::body, VelocityErrorFrame::inertial})
	{
		const auto v = run("full", steps, {}, frame);
		for (std::size_t i = 0; i < v.t.size(); ++i)
		{
			EXPECT_NEAR(v.pred_x[i], v.real_x[i], 1e-15);
			EXPECT_NEAR(v.pred_y[i], v.real_y[i], 1e-15);
		}
	}
	// (24) as printed, to first order: e_v = −G (v_By, −v_Bx, 0) Δψ = (−0.002, 0.01).
	const auto p =
	    run("full_p", steps, VelocityErrorModel::printed(), VelocityErrorFrame::inertial);
	EXPECT_NEAR(p.pred_x[0], -0.02 * 0.1, 1e-15);
	EXPECT_NEAR(p.pred_y[0], 0.02 * 0.5, 1e-15);
}

TEST(VelocityError, SequentialScalarUpdatesDifferFromOneStackedGain)
{
	// One step from e = 0 with H_Θ e_Θ = h: stacked, e = −G h; the filter's scalar updates
	// (v_Bx, then v_By with the innovation after the first) give e = −g_x h_x − g_y (h_y −
	// g_x,y h_x).
	std::vector<Step> steps(1);
	steps[0].yaw_true = 0.02;
	steps[0].v_est = steps[0].v_true = {0.5, 0.1};
	steps[0].G << 0.5, 0.1, 0, 0.2, 0.4, 0, 0, 0, 0;
	const auto seq = run("seq", steps, printedWith("sequential"), VelocityErrorFrame::inertial);
	const auto stk = run("stk", steps, VelocityErrorModel::printed(), VelocityErrorFrame::inertial);
	const double hx = 0.02 * 0.1, hy = -0.02 * 0.5;  // Δψ (v_By, −v_Bx)
	EXPECT_NEAR(stk.pred_x[0], -(0.5 * hx + 0.1 * hy), 1e-15);
	EXPECT_NEAR(stk.pred_y[0], -(0.2 * hx + 0.4 * hy), 1e-15);
	const double nu_y = hy - 0.2 * hx;  // innovation of v_By after the v_Bx update
	EXPECT_NEAR(seq.pred_x[0], -0.5 * hx - 0.1 * nu_y, 1e-15);
	EXPECT_NEAR(seq.pred_y[0], -0.2 * hx - 0.4 * nu_y, 1e-15);
}

TEST(VelocityError, ModelSpecifications)
{
	const auto d = VelocityErrorModel::parse("derived");
	EXPECT_EQ(d.yaw_sign, 1.0);
	EXPECT_TRUE(d.exact_rotation && d.frame_rotation && d.sequential && d.pre_update);
	const auto p = VelocityErrorModel::parse("printed");
	EXPECT_EQ(p.yaw_sign, -1.0);
	EXPECT_FALSE(p.exact_rotation || p.frame_rotation || p.sequential || p.pre_update);
	const auto m = VelocityErrorModel::parse("printed+sign,rotation");
	EXPECT_EQ(m.yaw_sign, 1.0);
	EXPECT_TRUE(m.frame_rotation);
	EXPECT_FALSE(m.exact_rotation || m.sequential || m.pre_update);
	EXPECT_THROW(VelocityErrorModel::parse("printed+sign,bogus"), std::invalid_argument);
	EXPECT_THROW(VelocityErrorModel::parse("paper"), std::invalid_argument);
	EXPECT_THROW(parseVelocityErrorFrame("world"), std::invalid_argument);
	EXPECT_NEAR(correlation({1, 2, 3}, {2, 4, 6}), 1.0, 1e-15);
	EXPECT_NEAR(correlation({1, 2, 3}, {3, 2, 1}), -1.0, 1e-15);
	EXPECT_EQ(correlation({1, 1, 1}, {3, 2, 1}), 0.0);
}
