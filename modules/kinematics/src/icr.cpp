#include <skidloc/kinematics/icr.h>

#include <cmath>

namespace skidloc::kinematics
{
std::optional<double> longitudinalIcr(const PlanarTwist& t, double min_yaw_rate)
{
	if (!(std::abs(t.yaw_rate) >= min_yaw_rate)) return std::nullopt;
	return -t.v_y / t.yaw_rate;  // eq. (3)
}

std::optional<IcrLocations> icrLocations(const PlanarTwist& t, double r, double omega_l,
                                         double omega_r, double min_yaw_rate)
{
	const auto S = longitudinalIcr(t, min_yaw_rate);
	if (!S) return std::nullopt;
	IcrLocations icr;
	icr.x = *S;
	icr.y_left = (t.v_x - r * omega_l) / t.yaw_rate;
	icr.y_right = (t.v_x - r * omega_r) / t.yaw_rate;
	icr.y_body = t.v_x / t.yaw_rate;
	return icr;
}

}  // namespace skidloc::kinematics
