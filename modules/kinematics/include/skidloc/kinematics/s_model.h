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

/** Eq. (10) through its two identifiable degrees of freedom, the values S0 = Ŝ(0) and
 *  S1 = Ŝ(±1) [m]: 1/Ŝ = (a2|γ| + a3)/a1 is linear in |γ|, so 1/Ŝ = (1 − |γ|)/S0 + |γ|/S1
 *  (docs/equations.md, "(9) γ and (10) Ŝ(γ)"). The form an estimator learns online: both
 *  are lengths, with priors in centimetres, and S0 = S1 is a constant ICR offset. */
struct SAnchors
{
	double s0 = 0, s1 = 0;  ///< [m], > 0

	static SAnchors of(const SModel& m) { return {m(0.0), m(1.0)}; }
	/** Where an online calibration of (10) starts: with `keep_law` (a fitted law, or S not
	 *  learned) the law's anchors; otherwise (the paper's law, learned) a constant S at its
	 *  S(±1). The paper's slope is its robot's, and a drive over a narrow band of |γ| cannot
	 *  correct a slope, only the level there (docs/equations.md, "Online calibration"). */
	static SAnchors calibrationStart(const SModel& m, bool keep_law)
	{
		return keep_law ? of(m) : SAnchors{m(1.0), m(1.0)};
	}
	/** The equivalent coefficients with a1 kept at `a1` [m]. */
	SModel coefficients(double a1 = 0.02148) const;
	/** Ŝ(γ) [m]; `dS_ds0`, `dS_ds1` get its partial derivatives. */
	double operator()(double gamma, double* dS_ds0 = nullptr, double* dS_ds1 = nullptr) const;
};

}  // namespace skidloc::kinematics
