#include <skidloc/kinematics/s_model.h>

#include <algorithm>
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

SModel SAnchors::coefficients(double a1) const
{
	// 1/Ŝ = a3/a1 + (a2/a1)|γ| = 1/S0 + (1/S1 − 1/S0)|γ|
	return {a1, a1 * (1.0 / s1 - 1.0 / s0), a1 / s0};
}

double SAnchors::operator()(double gamma, double* dS_ds0, double* dS_ds1) const
{
	const double g = std::min(std::abs(gamma), 1.0);
	const double inv = (1.0 - g) / s0 + g / s1;  // eq. (10): 1/Ŝ linear in |γ|
	const double S = 1.0 / inv;
	if (dS_ds0) *dS_ds0 = S * S * (1.0 - g) / (s0 * s0);
	if (dS_ds1) *dS_ds1 = S * S * g / (s1 * s1);
	return S;
}

}  // namespace skidloc::kinematics
