#include <skidloc/eval/chi_square.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace skidloc::eval
{
namespace
{
constexpr double kEps = 1e-15;
constexpr int kMaxIterations = 100000;

/** P(a, x) from its series e^{−x} x^a / Γ(a+1) · Σ_n x^n / ((a+1)…(a+n)); converges fast
 *  for x < a + 1 (Numerical Recipes §6.2, eq. 6.2.5). */
double gammaSeries(double a, double x)
{
	double term = 1.0 / a, sum = term;
	for (int n = 1; n < kMaxIterations; ++n)
	{
		term *= x / (a + n);
		sum += term;
		if (std::abs(term) < std::abs(sum) * kEps) break;
	}
	return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

/** Q(a, x) = 1 − P(a, x) from its continued fraction (Numerical Recipes eq. 6.2.7), evaluated
 *  by the modified Lentz method; converges fast for x ≥ a + 1. */
double gammaContinuedFraction(double a, double x)
{
	constexpr double tiny = std::numeric_limits<double>::min() / kEps;
	double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
	for (int i = 1; i < kMaxIterations; ++i)
	{
		const double an = -i * (i - a);
		b += 2.0;
		d = an * d + b;
		if (std::abs(d) < tiny) d = tiny;
		c = b + an / c;
		if (std::abs(c) < tiny) c = tiny;
		d = 1.0 / d;
		const double del = d * c;
		h *= del;
		if (std::abs(del - 1.0) < kEps) break;
	}
	return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}
}  // namespace

double regularizedLowerGamma(double a, double x)
{
	if (!(a > 0) || !(x >= 0))
		throw std::invalid_argument("incomplete gamma P(a, x) needs a > 0 and x >= 0, got a = " +
		                            std::to_string(a) + ", x = " + std::to_string(x));
	if (x == 0) return 0.0;
	if (std::isinf(x)) return 1.0;
	return x < a + 1.0 ? gammaSeries(a, x) : 1.0 - gammaContinuedFraction(a, x);
}

double chiSquareCdf(double dof, double x)
{
	return x <= 0 ? 0.0 : regularizedLowerGamma(0.5 * dof, 0.5 * x);
}

double chiSquareQuantile(double dof, double p)
{
	if (!(dof > 0) || !(p > 0 && p < 1))
		throw std::invalid_argument("chi-square quantile needs dof > 0 and 0 < p < 1, got dof = " +
		                            std::to_string(dof) + ", p = " + std::to_string(p));
	double lo = 0.0, hi = dof + 10.0;
	while (chiSquareCdf(dof, hi) < p) lo = hi, hi *= 2.0;  // the CDF is increasing in x
	while (hi - lo > 1e-12 * hi)
	{
		const double mid = 0.5 * (lo + hi);
		(chiSquareCdf(dof, mid) < p ? lo : hi) = mid;
	}
	return 0.5 * (lo + hi);
}
}  // namespace skidloc::eval
