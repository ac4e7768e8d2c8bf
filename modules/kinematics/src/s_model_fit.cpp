#include <skidloc/kinematics/s_model_fit.h>

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <string>

namespace skidloc::kinematics
{
namespace
{
// Model in the identifiable parameters p = a2/a1, q = a3/a1: Ŝ = 1/(p|γ| + q).
double residualsRms(const std::vector<SSample>& s, double p, double q)
{
	double sum = 0;
	for (const auto& x : s)
	{
		const double e = x.S - 1.0 / (p * std::abs(x.gamma) + q);
		sum += e * e;
	}
	return std::sqrt(sum / static_cast<double>(s.size()));
}
}  // namespace

SModelFit fitSModel(const std::vector<SSample>& samples, double a1)
{
	if (!(a1 > 0)) throw std::invalid_argument("fitSModel: a1 must be > 0");
	std::vector<SSample> s;
	s.reserve(samples.size());
	for (const auto& x : samples)
		if (std::isfinite(x.gamma) && std::isfinite(x.S)) s.push_back(x);
	if (s.size() < 3)
		throw std::invalid_argument("fitSModel: need at least 3 finite (gamma, S) samples, got " +
		                            std::to_string(s.size()));

	// Initial guess: linear least squares of 1/S on |γ| over the samples with S > 0.
	Eigen::Matrix2d AtA = Eigen::Matrix2d::Zero();
	Eigen::Vector2d Atb = Eigen::Vector2d::Zero();
	double gmin = 1e300, gmax = -1e300;
	for (const auto& x : s)
	{
		const double g = std::abs(x.gamma);
		gmin = std::min(gmin, g);
		gmax = std::max(gmax, g);
		if (x.S <= 0) continue;
		const Eigen::Vector2d a(g, 1.0);
		// Weight S² turns the 1/S residual into (approximately) the S residual.
		AtA += x.S * x.S * a * a.transpose();
		Atb += x.S * x.S * a / x.S;
	}
	if (gmax - gmin < 1e-9)
		throw std::invalid_argument(
		    "fitSModel: all samples have the same |gamma|; a2 is not observable");
	Eigen::Vector2d pq = AtA.ldlt().solve(Atb);
	if (!pq.allFinite() || pq[1] <= 0) pq = Eigen::Vector2d(0.0, 1.0 / std::abs(s[0].S));

	SModelFit fit;
	double rms = residualsRms(s, pq[0], pq[1]);
	for (fit.iterations = 0; fit.iterations < 50; ++fit.iterations)
	{
		Eigen::Matrix2d JtJ = Eigen::Matrix2d::Zero();
		Eigen::Vector2d Jte = Eigen::Vector2d::Zero();
		for (const auto& x : s)
		{
			const double g = std::abs(x.gamma);
			const double den = pq[0] * g + pq[1];
			const double e = x.S - 1.0 / den;
			// ∂e/∂p = g/den², ∂e/∂q = 1/den²
			const Eigen::Vector2d J(g / (den * den), 1.0 / (den * den));
			JtJ += J * J.transpose();
			Jte += J * e;
		}
		// Levenberg damping keeps the step safe far from the minimum.
		bool improved = false, converged = false;
		double lambda = 1e-9 * JtJ.trace();
		for (int k = 0; k < 20 && !improved; ++k, lambda *= 10)
		{
			Eigen::Matrix2d M = JtJ;
			M.diagonal().array() += lambda;
			const Eigen::Vector2d cand = pq - M.ldlt().solve(Jte);
			if (cand[1] <= 0 || cand[0] * gmax + cand[1] <= 0) continue;
			const double r = residualsRms(s, cand[0], cand[1]);
			if (r > rms) continue;
			improved = true;
			converged = rms - r < 1e-12 * (1 + rms);
			pq = cand;
			rms = r;
		}
		if (!improved || converged) break;
	}
	fit.model = SModel{a1, pq[0] * a1, pq[1] * a1};
	fit.rms_residual = rms;
	fit.samples_used = s.size();
	return fit;
}

}  // namespace skidloc::kinematics
