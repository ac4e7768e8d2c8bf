#pragma once
// Least-squares fit of the coefficients of eq. (10) to (γ, S) samples ("data-fitting", [1]).

#include <skidloc/kinematics/s_model.h>

#include <vector>

namespace skidloc::kinematics
{
struct SSample
{
	double gamma;  ///< eq. (9)
	double S;      ///< measured longitudinal ICR location [m], eq. (3)
};

struct SModelFit
{
	SModel model;
	double rms_residual = 0;  ///< RMS of S − Ŝ(γ) over the samples used [m]
	std::size_t samples_used = 0;
	int iterations = 0;
};

/** Fits Ŝ(γ) = a1/(a2|γ| + a3) by Gauss–Newton on the S residuals, started from the linear
 *  fit 1/S = (a2/a1)|γ| + a3/a1. Because (10) is invariant to scaling all coefficients, the
 *  result is normalised to the given `a1` [m] (default: the paper's 2.148 cm) and only a2 and
 *  a3 are free. Samples with non-finite values are ignored. Throws std::invalid_argument
 *  when fewer than 3 usable samples remain or all |γ| are equal (a2 is then unobservable). */
SModelFit fitSModel(const std::vector<SSample>& samples, double a1 = SModel{}.a1);

}  // namespace skidloc::kinematics
