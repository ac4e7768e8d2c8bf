#pragma once
// skidloc::WheelOdometry: planar dead reckoning with the skid-steer motion model (no IMU).

#include <skidloc/estimation/estimator.h>
#include <skidloc/kinematics/skid_steer_motion.h>

namespace skidloc
{
class WheelOdometry : public Estimator
{
	DEFINE_MRPT_OBJECT(WheelOdometry, skidloc)

public:
	struct Parameters
	{
		kinematics::MotionNoise noise;
		/** Use the lateral velocity −Ŝ(γ)ψ̇ of (3), (10); false gives differential-drive
		 *  odometry (v_Gy = 0). */
		bool lateral_from_s_model = true;

		void loadFrom(io::YamlSection& params);
	};

	void initialize(const io::RobotConfig& robot, io::YamlSection& params) override;
	bool onWheelSpeeds(const estimation::WheelSpeedSample& s) override;
	bool onOdometryIncrement(const estimation::OdometryIncrementSample& s) override;
	estimation::EstimatorState state() const override;

	const Parameters& parameters() const { return params_; }

private:
	Parameters params_;
	kinematics::SkidSteerGeometry geometry_;
	double t_ = 0;
	Eigen::Vector3d pose_ = Eigen::Vector3d::Zero();  ///< x, y [m], yaw [rad] of G
	Eigen::Matrix3d cov_ = Eigen::Matrix3d::Zero();
	kinematics::PlanarTwist twist_;
	double gamma_ = estimation::EstimatorState::kNaN, s_hat_ = estimation::EstimatorState::kNaN;

	void compose(const Eigen::Vector3d& delta, const Eigen::Matrix3d& delta_cov);
};

}  // namespace skidloc
