#pragma once
// Skid motion stability, paper §IV-B: the S dynamics (28)/(30) and the turning-radius
// condition (31).

#include <skidloc/kinematics/s_model.h>

namespace skidloc::dynamics
{
struct StabilityGeometry
{
	double wheel_radius = 0.1075;  ///< r [m]
	double track_width = 0.40;     ///< W [m]
	double wheelbase = 0.27;       ///< L [m]
	double mass = 12.0;            ///< m [kg]
	double yaw_inertia = 0.5;      ///< I_G [kg m²]
};

/** a_I = 1 + m(W² + L²)/(4 I_G), after eq. (28). */
double aI(const StabilityGeometry& g);

/** Right-hand side of (31): the smallest turning radius y_Gc = v_Gx/ψ̇ of a stable motion,
 *  2 a_I I_G/(m W) [m]. */
double minStableTurningRadius(const StabilityGeometry& g);

/** The decay rate of S in (28): Ṡ = −rate·S with
 *  rate = (gK v2/2)(a_I − (m/(2I_G)) W y_Gc v1/v2), for the stable region (σ1 = 0, σ2 = 1).
 *  Negative when the motion is unstable (S grows). */
double sDecayRate28(const StabilityGeometry& g, double K, double omega_l, double omega_r,
                    double y_Gc, double gravity = 9.81);

/** ζ1, ζ2 of eq. (30) for the Ŝ(γ) law `s`. */
struct Zeta
{
	double zeta1, zeta2;
};
Zeta zeta30(const StabilityGeometry& g, const kinematics::SModel& s, double K, double v2,
            double y_Gc, double gravity = 9.81);

/** What (9), (10) and (31) predict for a pair of wheel speeds without slip. */
struct TurnPrediction
{
	double turning_radius;     ///< y_Gc = v_Gx/ψ̇ [m] (signed: > 0 turning left); ±inf straight
	double gamma;              ///< eq. (9)
	double s_hat;              ///< eq. (10) [m]
	double min_stable_radius;  ///< eq. (31) [m]
	bool stable;               ///< |turning_radius| ≥ min_stable_radius
};
TurnPrediction predictTurn(const StabilityGeometry& g, const kinematics::SModel& s, double omega_l,
                           double omega_r);

}  // namespace skidloc::dynamics
