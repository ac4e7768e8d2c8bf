#include <skidloc/mrpt/CActionSkidSteerMovement.h>

#include <mrpt/serialization/CArchive.h>
#include <mrpt/system/datetime.h>

#include <cmath>
#include <ostream>

IMPLEMENTS_SERIALIZABLE(CActionSkidSteerMovement, mrpt::obs::CAction, skidloc)

namespace skidloc
{
uint8_t CActionSkidSteerMovement::serializeGetVersion() const
{
	return 0;
}

void CActionSkidSteerMovement::serializeTo(mrpt::serialization::CArchive& out) const
{
	out << timestamp << dt << omega_left << omega_right << slip_left << slip_right;
	out << has_encoder_ticks << encoder_ticks_left << encoder_ticks_right;
	out << geometry.wheel_radius << geometry.track_width << geometry.s_model.a1
	    << geometry.s_model.a2 << geometry.s_model.a3;
	out << noise.omega_rel << noise.omega_abs << noise.s_std;
}

void CActionSkidSteerMovement::serializeFrom(mrpt::serialization::CArchive& in, uint8_t version)
{
	switch (version)
	{
		case 0:
			in >> timestamp >> dt >> omega_left >> omega_right >> slip_left >> slip_right;
			in >> has_encoder_ticks >> encoder_ticks_left >> encoder_ticks_right;
			in >> geometry.wheel_radius >> geometry.track_width >> geometry.s_model.a1 >>
			    geometry.s_model.a2 >> geometry.s_model.a3;
			in >> noise.omega_rel >> noise.omega_abs >> noise.s_std;
			break;
		default:
			MRPT_THROW_UNKNOWN_SERIALIZATION_VERSION(version);
	}
}

mrpt::poses::CPosePDFGaussian CActionSkidSteerMovement::poseIncrement() const
{
	const kinematics::WheelState w{omega_left, omega_right, slip_left, slip_right};
	const auto inc = kinematics::skidSteerIncrement(geometry, w, dt, noise);
	mrpt::math::CMatrixDouble33 cov;
	for (int i = 0; i < 3; ++i)
		for (int j = 0; j < 3; ++j) cov(i, j) = inc.cov(i, j);
	return {mrpt::poses::CPose2D(inc.delta[0], inc.delta[1], inc.delta[2]), cov};
}

mrpt::obs::CActionRobotMovement2D CActionSkidSteerMovement::toRobotMovement2D() const
{
	mrpt::obs::CActionRobotMovement2D a;
	a.timestamp = timestamp;
	const auto inc = poseIncrement();
	a.rawOdometryIncrementReading = inc.mean;
	a.estimationMethod = mrpt::obs::CActionRobotMovement2D::emOdometry;
	a.poseChange = mrpt::poses::CPosePDFGaussian::Create(inc);
	const kinematics::WheelState w{omega_left, omega_right, slip_left, slip_right};
	const auto tw = kinematics::skidSteerTwist(geometry, w);
	a.hasVelocities = true;
	a.velocityLocal = {tw.v_x, tw.v_y, tw.yaw_rate};
	if (has_encoder_ticks)
	{
		a.hasEncodersInfo = true;
		a.encoderLeftTicks = static_cast<int32_t>(encoder_ticks_left);
		a.encoderRightTicks = static_cast<int32_t>(encoder_ticks_right);
	}
	return a;
}

void CActionSkidSteerMovement::getDescriptionAsText(std::ostream& o) const
{
	CAction::getDescriptionAsText(o);
	const auto inc = poseIncrement();
	o << "Skid-steer wheel speeds over dt = " << dt << " s\n";
	o << "  omega_left  = " << omega_left << " rad/s, slip_left  = " << slip_left << "\n";
	o << "  omega_right = " << omega_right << " rad/s, slip_right = " << slip_right << "\n";
	if (has_encoder_ticks)
		o << "  encoder ticks (L, R) = " << encoder_ticks_left << ", " << encoder_ticks_right
		  << "\n";
	o << "  geometry: r = " << geometry.wheel_radius << " m, W = " << geometry.track_width
	  << " m, S-model a1..a3 = " << geometry.s_model.a1 << " m, " << geometry.s_model.a2 << ", "
	  << geometry.s_model.a3 << "\n";
	o << "  pose increment (x, y, yaw) = " << inc.mean.x() << " m, " << inc.mean.y() << " m, "
	  << inc.mean.phi() << " rad\n";
	o << "  covariance:\n" << inc.cov << "\n";
}

}  // namespace skidloc
