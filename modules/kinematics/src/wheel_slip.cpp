#include <skidloc/kinematics/wheel_slip.h>

#include <algorithm>
#include <cmath>

namespace skidloc::kinematics
{
double wheelSlip(double r, double omega, double v_x, double min_rim_speed)
{
	const double rim = r * omega;
	if (std::abs(rim) < min_rim_speed) return 0.0;
	return (rim - v_x) / rim;  // eq. (2)
}

ClippedSlips clipSlips(double omega_l, double omega_r, double lambda_l, double lambda_r)
{
	// eq. (7): λ'_L = max{λ_L,0} if ω_L ≥ ω_R, else min{λ_L,0};
	//          λ'_R = max{λ_R,0} if ω_L ≤ ω_R, else min{λ_R,0}.
	ClippedSlips c{};
	c.left = omega_l >= omega_r ? std::max(lambda_l, 0.0) : std::min(lambda_l, 0.0);
	c.right = omega_l <= omega_r ? std::max(lambda_r, 0.0) : std::min(lambda_r, 0.0);
	return c;
}

}  // namespace skidloc::kinematics
