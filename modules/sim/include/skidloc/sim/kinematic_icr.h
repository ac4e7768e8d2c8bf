#pragma once
// A second, independent truth for the estimators: the kinematic ICR model of tracked and
// skid-steered vehicles (Martínez et al., IJRR 2005; Mandow et al., IROS 2007; Pentzer et
// al., JFR 2014). Each side's contact points turn about their own instantaneous centre of
// rotation, at y_l (left) and y_r (right) in B, and the robot's ICR lies at x_v ahead of G.
// No tyre forces, no Ŝ(γ) law: the parameters are per terrain material, vary slowly, and the
// body follows the kinematic twist with a short lag (the platform's inertia), so the IMU sees
// finite accelerations. docs/simulator.md, "The kinematic ICR model".

#include <skidloc/dynamics/robot_dynamics.h>
#include <skidloc/io/robot_config.h>

#include <array>
#include <map>
#include <random>
#include <string>

namespace skidloc::sim
{
/** The kinematic parameters of one ground material. */
struct IcrMaterial
{
	/** |y| of the left and right track ICRs in units of W/2: 1 is a slip-free track, a real
	 *  skid-steered robot on firm ground has 1.2–2 (Mandow et al. measured about 1.5 for a
	 *  Pioneer 3-AT). */
	double icr_left = 1.3, icr_right = 1.3;
	double icr_x = 0.04;            ///< x_v, the ICRs' offset ahead of G [m] (the paper's S)
	double turn_gain = 0.0;         ///< the expansion grows by this times |κ| in a turn [-]
	double variation = 0.05;        ///< relative σ of the slow variation of y_l, y_r [-]
	double icr_x_variation = 0.01;  ///< σ of the slow variation of x_v [m]
	double variation_time = 5.0;    ///< their correlation time [s]
	/** A lateral drift on this material, as on a slippery side slope [m/s], and its direction
	 *  in the world frame [rad]: the robot slides. */
	double drift_speed = 0.0, drift_direction = -M_PI / 2;
};

struct KinematicIcrParams
{
	double response_time = 0.15;                   ///< lag of the body's twist [s]
	IcrMaterial defaults;                          ///< for materials not listed
	std::map<std::string, IcrMaterial> materials;  ///< by terrain material name

	const IcrMaterial& of(const std::string& material) const;
};

class KinematicIcrModel
{
public:
	/** `robot`: the true geometry of the simulated robot. Draws its slow variations from
	 *  its own random engine, seeded by `seed`. */
	KinematicIcrModel(const KinematicIcrParams& p, const io::RobotConfig& robot,
	                  unsigned long seed);

	/** What happens at state s for wheel speeds ω_L, ω_R [rad/s] on the ground under each
	 *  wheel: the derivative, wheel slips, accelerations (like robotDynamics()). */
	dynamics::DynamicsOutput evaluate(
	    const dynamics::PlanarState& s, double omega_l, double omega_r,
	    const std::array<const dynamics::TerrainMaterial*, dynamics::kWheels>& ground) const;

	/** One step of dt [s]: the slow variations advance, the twist relaxes towards the
	 *  kinematic one, the pose is integrated at the step's mean velocity. */
	dynamics::PlanarState step(
	    const dynamics::PlanarState& s, double omega_l, double omega_r,
	    const std::array<const dynamics::TerrainMaterial*, dynamics::kWheels>& ground, double dt);

	/** The kinematic twist (v_x, v_y, ψ̇) of G the ICRs give [m/s, m/s, rad/s]. */
	Eigen::Vector3d targetTwist(
	    const dynamics::PlanarState& s, double omega_l, double omega_r,
	    const std::array<const dynamics::TerrainMaterial*, dynamics::kWheels>& ground) const;

private:
	KinematicIcrParams p_;
	double r_, W_, L_;
	std::mt19937_64 rng_;
	std::normal_distribution<double> n_{0.0, 1.0};
	Eigen::Vector3d variation_ = Eigen::Vector3d::Zero();  ///< unit Gauss–Markov, y_l, y_r, x_v
};

}  // namespace skidloc::sim
