#include <skidloc/kinematics/s_model.h>

#include <cmath>

namespace skidloc::kinematics
{
double gammaFromWheels(double omega_l, double omega_r, double lambda_l, double lambda_r,
                       double* dg_dl, double* dg_dr)
{
	const double a = (1.0 - lambda_l) * omega_l;
	const double b = (1.0 - lambda_r) * omega_r;
	const double den = a + b;
	double g = 0, dga = 0, dgb = 0;
	if (std::abs(den) > 1e-12)
	{
		g = (a - b) / den;  // eq. (9) multiplied through by ω_L
		dga = 2.0 * b / (den * den);
		dgb = -2.0 * a / (den * den);
	}
	else if (std::abs(a) > 0)
	{
		g = a > 0 ? 1.0 : -1.0;  // pure spin: the clamped limit
	}
	if (g > 1.0 || g < -1.0)
	{
		g = g > 0 ? 1.0 : -1.0;
		dga = dgb = 0;
	}
	if (dg_dl) *dg_dl = dga * (1.0 - lambda_l);
	if (dg_dr) *dg_dr = dgb * (1.0 - lambda_r);
	return g;
}

double SModel::operator()(double gamma, double* dS_dgamma) const
{
	const double den = a2 * std::abs(gamma) + a3;
	if (dS_dgamma)
	{
		const double sgn = gamma > 0 ? 1.0 : (gamma < 0 ? -1.0 : 0.0);
		*dS_dgamma = -a1 * a2 * sgn / (den * den);
	}
	return a1 / den;  // eq. (10)
}

}  // namespace skidloc::kinematics
