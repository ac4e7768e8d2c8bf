#include <skidloc/estimation/wheel_odometry.h>
#include <skidloc/kinematics/s_model.h>

#include <cmath>

IMPLEMENTS_MRPT_OBJECT(WheelOdometry, skidloc::Estimator, skidloc)

namespace skidloc
{
void WheelOdometry::Parameters::loadFrom(io::YamlSection& p)
{
	const auto nonneg = io::YamlSection::nonNegative();
	noise.omega_rel = p.number("omega_rel", noise.omega_rel, nonneg);
	noise.omega_abs = p.number("omega_abs", noise.omega_abs, nonneg);
	noise.s_std = p.number("s_std", noise.s_std, nonneg);
	lateral_from_s_model = p.boolean("lateral_from_s_model", lateral_from_s_model);
	p.rejectUnknownKeys();
}

void WheelOdometry::initialize(const io::RobotConfig& robot, io::YamlSection& params)
{
	params_.loadFrom(params);
	geometry_ = robot.geometry();
	// Without slips the yaw rate is r (ω_R − ω_L)/W_e: robot.yaml's effective track width
	// when calibrated (`skidloc calibrate`), the wheel spacing otherwise.
	geometry_.track_width = robot.yawTrackWidth();
	if (!params_.lateral_from_s_model) geometry_.s_model = kinematics::SModel{0.0, 0.0, 1.0};
}

void WheelOdometry::compose(const Eigen::Vector3d& d, const Eigen::Matrix3d& d_cov)
{
	// pose ⊕ d in SE(2), with first-order covariance propagation.
	const double c = std::cos(pose_[2]), s = std::sin(pose_[2]);
	Eigen::Matrix3d J_pose;
	J_pose << 1, 0, -s * d[0] - c * d[1],  //
	    0, 1, c * d[0] - s * d[1],         //
	    0, 0, 1;
	Eigen::Matrix3d J_d;
	J_d << c, -s, 0,  //
	    s, c, 0,      //
	    0, 0, 1;
	pose_ += Eigen::Vector3d(c * d[0] - s * d[1], s * d[0] + c * d[1], d[2]);
	pose_[2] = std::atan2(std::sin(pose_[2]), std::cos(pose_[2]));
	cov_ = J_pose * cov_ * J_pose.transpose() + J_d * d_cov * J_d.transpose();
	cov_ = 0.5 * (cov_ + cov_.transpose());
}

bool WheelOdometry::onWheelSpeeds(const estimation::WheelSpeedSample& s)
{
	const kinematics::WheelState w{s.omega_l, s.omega_r, 0.0, 0.0};  // no slip is observable
	const auto inc = kinematics::skidSteerIncrement(geometry_, w, s.dt, params_.noise);
	twist_ = inc.twist;
	gamma_ = inc.gamma;
	s_hat_ = inc.S;
	compose(inc.delta, inc.cov);
	t_ = s.t;
	return true;
}

bool WheelOdometry::onOdometryIncrement(const estimation::OdometryIncrementSample& s)
{
	if (s.dt > 0)
	{
		twist_.v_x = s.delta[0] / s.dt;
		twist_.v_y = s.delta[1] / s.dt;
		twist_.yaw_rate = s.delta[2] / s.dt;
	}
	compose(s.delta, s.cov);
	t_ = s.t;
	return true;
}

estimation::EstimatorState WheelOdometry::state() const
{
	estimation::EstimatorState st;
	st.t = t_;
	st.position = {pose_[0], pose_[1], 0.0};
	st.euler = {0.0, 0.0, pose_[2]};
	st.velocity_body = {twist_.v_x, twist_.v_y, 0.0};
	st.yaw_rate = twist_.yaw_rate;
	const int idx[3] = {0, 1, 5};  // x, y, yaw in (x, y, z, roll, pitch, yaw)
	for (int i = 0; i < 3; ++i)
		for (int j = 0; j < 3; ++j) st.pose_cov(idx[i], idx[j]) = cov_(i, j);
	st.slip_l = st.slip_r = 0.0;  // dead reckoning assumes no slip
	st.gamma = gamma_;
	st.s_hat = s_hat_;
	return st;
}

}  // namespace skidloc
