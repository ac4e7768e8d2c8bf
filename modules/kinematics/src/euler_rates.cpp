#include <skidloc/kinematics/euler_rates.h>

#include <cmath>

namespace skidloc::kinematics
{
Eigen::Vector3d eulerRates(const Euler& e, const Eigen::Vector3d& w, Eigen::Matrix3d* J_euler,
                           Eigen::Matrix3d* J_omega)
{
	const double sf = std::sin(e[0]), cf = std::cos(e[0]);
	const double ct = std::cos(e[1]), tt = std::tan(e[1]);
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

}  // namespace skidloc::kinematics
