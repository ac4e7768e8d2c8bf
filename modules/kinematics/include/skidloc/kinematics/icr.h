#pragma once
// Instantaneous centres of rotation and the longitudinal ICR location S, eq. (3).

#include <optional>

namespace skidloc::kinematics
{
/** Body-frame planar twist of the geometric centre G. */
struct PlanarTwist
{
	double v_x = 0;       ///< forward speed of G [m/s]
	double v_y = 0;       ///< lateral speed of G, left positive [m/s]
	double yaw_rate = 0;  ///< ψ̇ [rad/s], counter-clockwise positive
};

/** S = −v_Gy/ψ̇, eq. (3) [m]. Empty when |ψ̇| < min_yaw_rate [rad/s]: S has no meaning
 *  when the robot does not turn, and dividing by a tiny yaw rate only amplifies noise. */
std::optional<double> longitudinalIcr(const PlanarTwist& twist, double min_yaw_rate);

/** ICR_l, ICR_r, ICR_G in the body frame (docs/equations.md, "ICR locations").
 *  All three share x = S (eq. (3)); y_G = v_Gx/ψ̇ is the turning radius of G used in (31);
 *  y_l = (v_Gx − rω_L)/ψ̇ and y_r = (v_Gx − rω_R)/ψ̇ are where the left/right treads'
 *  contact material has zero velocity (both equal ±W/2 without slip). */
struct IcrLocations
{
	double x = 0;                                ///< S [m]
	double y_left = 0, y_right = 0, y_body = 0;  ///< [m]
};
std::optional<IcrLocations> icrLocations(const PlanarTwist& twist, double r, double omega_l,
                                         double omega_r, double min_yaw_rate);

}  // namespace skidloc::kinematics
