#pragma once
// Planar dynamics of the four-wheel skid-steered robot driven by commanded wheel speeds
// (paper §IV-A, generalised: docs/equations.md, "Robot dynamics").

#include <skidloc/dynamics/friction.h>

#include <Eigen/Core>
#include <array>

namespace skidloc::dynamics
{
/** Wheel order of the paper: 0 front-left, 1 rear-left, 2 front-right, 3 rear-right. */
constexpr int kWheels = 4;

struct RobotDynamicsParams
{
	double wheel_radius = 0.1075;  ///< r [m]
	double track_width = 0.40;     ///< W [m]
	double wheelbase = 0.27;       ///< L [m]
	double mass = 12.0;            ///< m [kg]
	double yaw_inertia = 0.5;      ///< I about the mass centre [kg m²]
	double mass_centre_x = 0.0;    ///< x of the mass centre in B [m] (ahead of G if > 0)
	double gravity = 9.81;         ///< g [m/s²]
	/** Below this rim or wheel speed [m/s] slips are normalised by it instead (slip (2) is
	 *  singular at standstill). */
	double slip_speed_floor = 0.05;

	/** Wheel contact positions in B [m]. */
	Eigen::Vector2d wheelPosition(int i) const;
	/** Static normal load of wheel i [N] with the mass centre at mass_centre_x. */
	double normalLoad(int i) const;
};

/** State of G: pose in the world and velocity in B. */
struct PlanarState
{
	double x = 0, y = 0, yaw = 0;  ///< [m, m, rad]
	double v_x = 0, v_y = 0;       ///< velocity of G in B [m/s]
	double yaw_rate = 0;           ///< [rad/s]

	Eigen::Matrix<double, 6, 1> vec() const { return {x, y, yaw, v_x, v_y, yaw_rate}; }
	static PlanarState fromVec(const Eigen::Matrix<double, 6, 1>& s)
	{
		return {s[0], s[1], s[2], s[3], s[4], s[5]};
	}
};

/** What happens at one wheel. */
struct WheelContact
{
	double slip = 0;                  ///< longitudinal slip λ, eq. (2) (regularised at low speed)
	double lateral_slip = 0;          ///< β = v_y/(r|ω|)
	double normal_force = 0;          ///< N [N]
	double force_x = 0, force_y = 0;  ///< in B [N]
	bool sliding = false;             ///< |λ| > λ_m or |β| > β_m of its material
};

struct DynamicsOutput
{
	Eigen::Matrix<double, 6, 1> state_dot;  ///< d/dt of PlanarState::vec()
	std::array<WheelContact, kWheels> wheels;
	Eigen::Vector3d accel_body = Eigen::Vector3d::Zero();  ///< a_G in B (with centripetal)
	double yaw_accel = 0;                                  ///< ψ̈ [rad/s²]
};

/** The right-hand side of the equations of motion, for wheel speeds ω_L, ω_R [rad/s] and
 *  the material under each wheel. */
DynamicsOutput robotDynamics(const RobotDynamicsParams& p, const PlanarState& s, double omega_l,
                             double omega_r,
                             const std::array<const TerrainMaterial*, kWheels>& ground);

/** Longitudinal slip of eq. (2), regularised: λ = (rω − v)/(sgn(rω)·max(|rω|, floor)). */
double regularisedSlip(double rim_speed, double v_x, double floor);

}  // namespace skidloc::dynamics
