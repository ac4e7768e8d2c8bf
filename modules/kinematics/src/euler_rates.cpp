#include <skidloc/kinematics/euler_rates.h>

#include <cmath>

namespace skidloc::kinematics
{
namespace
{
/** (4c)–(4e) from sin φ, cos φ, cos θ, tan θ. */
Eigen::Vector3d ratesFrom(double sf, double cf, double ct, double tt, const Eigen::Vector3d& w,
                          Eigen::Matrix3d* J_euler, Eigen::Matrix3d* J_omega)
{
	const double sec2 = 1.0 / (ct * ct);

	const double a = sf * w[1] + cf * w[2];  // appears in (4c) and (4e)
	const double b = cf * w[1] - sf * w[2];  // its derivative w.r.t. φ; also (4d)

	Eigen::Vector3d rates;
	rates[0] = w[0] + tt * a;  // eq. (4c)
	rates[1] = b;              // eq. (4d)
	rates[2] = a / ct;         // eq. (4e)

	if (J_euler)
	{
		// Columns: ∂/∂φ, ∂/∂θ, ∂/∂ψ (f_Θ does not depend on ψ).
		*J_euler << tt * b, sec2 * a, 0,  //
		    -a, 0, 0,                     //
		    b / ct, a * tt / ct, 0;
	}
	if (J_omega)
	{
		*J_omega << 1, tt * sf, tt * cf,  //
		    0, cf, -sf,                   //
		    0, sf / ct, cf / ct;
	}
	return rates;
}
}  // namespace

Eigen::Vector3d eulerRates(const Euler& e, const Eigen::Vector3d& w, Eigen::Matrix3d* J_euler,
                           Eigen::Matrix3d* J_omega)
{
	// Roll and pitch only: cheaper than the three sincos of an EulerTrig.
	return ratesFrom(std::sin(e[0]), std::cos(e[0]), std::cos(e[1]), std::tan(e[1]), w, J_euler,
	                 J_omega);
}

Eigen::Vector3d eulerRates(const EulerTrig& t, const Eigen::Vector3d& w, Eigen::Matrix3d* J_euler,
                           Eigen::Matrix3d* J_omega)
{
	return ratesFrom(t.sf, t.cf, t.ct, t.st / t.ct, w, J_euler, J_omega);
}

}  // namespace skidloc::kinematics
