#pragma once
// The non-dimensional turning variable γ, eq. (9), and the empirical law Ŝ(γ), eq. (10).

namespace skidloc::kinematics
{
/** γ of eq. (9), written as (v_L − v_R)/(v_L + v_R) with v = (1−λ)ω, which equals (9)
 *  after multiplying by ω_L (so it needs no division by ω_L). For positive wheel speeds and
 *  |λ| ≤ 1, |γ| ≤ 1 as the paper states; outside that domain (counter-rotating sides, the
 *  robot spinning in place) the value is clamped to [−1, 1], its limit for one side stopped.
 *  Returns 0 when both sides stand still. `J` receives [∂γ/∂ω_L, ∂γ/∂ω_R]. */
double gammaFromWheels(double omega_l, double omega_r, double lambda_l, double lambda_r,
                       double* dgamma_domega_l = nullptr, double* dgamma_domega_r = nullptr);

/** Coefficients of eq. (10). a1 in metres, a2 and a3 dimensionless. (10) only fixes the
 *  ratios a2/a1 and a3/a1 (scaling all three leaves Ŝ unchanged): see fitSModel(). */
struct SModel
{
	double a1 = 0.02148;  ///< [m] (the paper: 2.148 cm)
	double a2 = 0.249;
	double a3 = 0.039;

	/** Ŝ(γ) = a1/(a2|γ| + a3), eq. (10) [m]. `dS_dgamma` gets ∂Ŝ/∂γ (0 at γ = 0). */
	double operator()(double gamma, double* dS_dgamma = nullptr) const;
};

}  // namespace skidloc::kinematics
