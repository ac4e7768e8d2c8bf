#include <skidloc/kinematics/body_velocity.h>
#include <skidloc/kinematics/wheel_slip.h>

namespace skidloc::kinematics
{
double forwardSpeedFromWheels(double r, const WheelState& w, bool clip)
{
	ClippedSlips s{w.lambda_l, w.lambda_r};
	if (clip) s = clipSlips(w.omega_l, w.omega_r, w.lambda_l, w.lambda_r);  // eq. (7)
	return 0.5 * r * ((w.omega_l + w.omega_r) - (s.left * w.omega_l + s.right * w.omega_r));
}

double yawRateFromWheels(double r, double W, const WheelState& w)
{
	return (wheelCentreSpeed(r, w.omega_r, w.lambda_r) -
	        wheelCentreSpeed(r, w.omega_l, w.lambda_l)) /
	       W;
}

double imuForwardVelocity(double v_Gx, double yaw_rate, double imu_y)
{
	return v_Gx - imu_y * yaw_rate;  // eq. (6), IMU offset derived
}

double imuLateralVelocity(double S, double yaw_rate, double imu_x)
{
	return (imu_x - S) * yaw_rate;  // eq. (8) with S from (3)
}

PlanarTwist twistFromWheels(double r, double W, const WheelState& w, double S, bool clip)
{
	PlanarTwist t;
	t.v_x = forwardSpeedFromWheels(r, w, clip);
	t.yaw_rate = yawRateFromWheels(r, W, w);
	t.v_y = -S * t.yaw_rate;  // eq. (3)
	return t;
}

}  // namespace skidloc::kinematics
