#include <skidloc/dynamics/friction.h>

#include <algorithm>
#include <cmath>

namespace skidloc::dynamics
{
double FrictionCurve::sigma1(double l) const
{
	return l < lambda_m ? 0.0 : (1.0 - alpha * lambda_m) / (1.0 - lambda_m) * lambda_m;
}

double FrictionCurve::sigma2(double l) const
{
	return l < lambda_m ? 1.0 : -(1.0 - alpha) / (1.0 - lambda_m) * lambda_m;
}

double FrictionCurve::mu(double lambda) const
{
	const double a = std::min(std::abs(lambda), 1.0);
	const double m = K * (sigma1(a) + sigma2(a) * a);  // eq. (25) with sgn(λ)λ = |λ|
	return lambda < 0 ? -m : m;
}

}  // namespace skidloc::dynamics
