#pragma once
// skidloc::CActionSkidSteerMovement: the wheel speeds of a skid-steered robot over an interval,
// as an MRPT action. Its motion model (the ICR/slip kinematics of paper §III-A) gives the pose
// increment and its covariance; it converts to CActionRobotMovement2D for MRPT's own apps.

#include <skidloc/kinematics/skid_steer_motion.h>

#include <mrpt/obs/CAction.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/poses/CPosePDFGaussian.h>

namespace skidloc
{
class CActionSkidSteerMovement : public mrpt::obs::CAction
{
	DEFINE_SERIALIZABLE(CActionSkidSteerMovement, skidloc)

public:
	// `timestamp` (from CAction) is the END of the interval.
	double dt = 0;                           ///< interval length [s]
	double omega_left = 0, omega_right = 0;  ///< mean wheel angular speeds [rad/s]
	double slip_left = 0, slip_right = 0;    ///< λ_L, λ_R, eq. (2), if known (else 0)
	/** Encoder readings at the interval end, if the source had them. */
	bool has_encoder_ticks = false;
	int64_t encoder_ticks_left = 0, encoder_ticks_right = 0;

	/** The robot geometry and Ŝ(γ) law the motion model uses. */
	kinematics::SkidSteerGeometry geometry;
	kinematics::MotionNoise noise;

	/** Pose increment of G (body frame at the interval start) with its covariance. */
	mrpt::poses::CPosePDFGaussian poseIncrement() const;

	/** The same increment as an MRPT odometry action (Gaussian poseChange, velocities set),
	 *  for MRPT's particle filters and SLAM apps. */
	mrpt::obs::CActionRobotMovement2D toRobotMovement2D() const;

	void getDescriptionAsText(std::ostream& o) const override;
};

}  // namespace skidloc
