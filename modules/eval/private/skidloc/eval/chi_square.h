#pragma once
// The χ² distribution's CDF and quantiles, for the consistency tests of consistency.h: the
// regularised lower incomplete gamma function P(a, x) by its series (x < a + 1) and by the
// continued fraction of Q = 1 − P (modified Lentz), as in Press et al., Numerical Recipes, 3rd
// ed., §6.2; quantiles by bisection on the CDF.

namespace skidloc::eval
{
/** P(a, x) = γ(a, x) / Γ(a) for a > 0, x ≥ 0, to about 1e-14. Throws std::invalid_argument
 *  for a ≤ 0, x < 0 or NaN. */
double regularizedLowerGamma(double a, double x);

/** The CDF of χ² with `dof` degrees of freedom: P(dof/2, x/2). 0 for x ≤ 0. */
double chiSquareCdf(double dof, double x);

/** The p-quantile of χ² with `dof` > 0 degrees of freedom, p in (0, 1): the x with
 *  chiSquareCdf(dof, x) = p, by bisection to a relative 1e-12. Throws std::invalid_argument
 *  outside those ranges. */
double chiSquareQuantile(double dof, double p);
}  // namespace skidloc::eval
