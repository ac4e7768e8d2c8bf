#include <skidloc/eval/chi_square.h>
#include <skidloc/eval/consistency.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace skidloc::eval
{
namespace
{
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTimeTolerance = 1e-3;  // [s], as the truth is matched in state_metrics

double meanOf(const std::vector<double>& v)
{
	return v.empty() ? kNaN : std::accumulate(v.begin(), v.end(), 0.0) / v.size();
}

/** Index of the sample of `t` (sorted) within kTimeTolerance of `x`, or -1. */
long findTime(const std::vector<double>& t, double x)
{
	const auto it = std::lower_bound(t.begin(), t.end(), x - kTimeTolerance);
	if (it == t.end() || std::abs(*it - x) > kTimeTolerance) return -1;
	return it - t.begin();
}
}  // namespace

NeesSeries NeesSeries::of(const std::vector<PoseError>& errors)
{
	NeesSeries s;
	for (const auto& pe : errors)
	{
		const Eigen::LLT<Eigen::Matrix3d> llt(pe.P);
		if (!pe.P.allFinite() || !pe.e.allFinite() || llt.info() != Eigen::Success)
		{
			++s.skipped;
			continue;
		}
		// NEES: eᵀ P⁻¹ e = |L⁻¹ e|² with P = L Lᵀ.
		const Eigen::Vector3d w = llt.matrixL().solve(pe.e);
		s.t.push_back(pe.t);
		s.nees.push_back(w.squaredNorm());
		s.ratio_x.push_back(pe.e.x() * pe.e.x() / pe.P(0, 0));
		s.ratio_y.push_back(pe.e.y() * pe.e.y() / pe.P(1, 1));
		s.ratio_yaw.push_back(pe.e.z() * pe.e.z() / pe.P(2, 2));
	}
	return s;
}

NeesStats NeesStats::of(const NeesSeries& s)
{
	NeesStats r;
	r.samples = s.nees.size();
	r.skipped = s.skipped;
	r.mean = meanOf(s.nees);
	r.band_low = chiSquareQuantile(3, 0.025);
	r.band_high = chiSquareQuantile(3, 0.975);
	const auto inside =
	    std::count_if(s.nees.begin(), s.nees.end(),
	                  [&](double e) { return e >= r.band_low && e <= r.band_high; });
	r.inside_band = s.nees.empty() ? kNaN : double(inside) / s.nees.size();
	r.mean_x = meanOf(s.ratio_x);
	r.mean_y = meanOf(s.ratio_y);
	r.mean_yaw = meanOf(s.ratio_yaw);
	return r;
}

MultiRunNees MultiRunNees::of(const std::vector<NeesSeries>& runs)
{
	if (runs.empty()) throw std::invalid_argument("the N-run NEES test needs at least one run");
	MultiRunNees m;
	m.runs = runs.size();
	std::size_t shortest = runs.front().nees.size();
	for (const auto& r : runs) shortest = std::min(shortest, r.nees.size());
	std::vector<long> idx(runs.size());
	for (std::size_t k = 0; k < runs.front().t.size(); ++k)
	{
		const double tk = runs.front().t[k];
		bool all = true;
		for (std::size_t r = 0; r < runs.size() && all; ++r)
			all = (idx[r] = findTime(runs[r].t, tk)) >= 0;
		if (!all) continue;
		double sum = 0;  // ε̄_k = (1/N) Σ_i ε_k^i
		for (std::size_t r = 0; r < runs.size(); ++r) sum += runs[r].nees[idx[r]];
		m.t.push_back(tk);
		m.eps_bar.push_back(sum / runs.size());
	}
	m.times = m.t.size();
	if (m.times == 0 || 2 * m.times < shortest)
		throw std::invalid_argument("the runs share only " + std::to_string(m.times) +
		                            " sample times (the shortest has " + std::to_string(shortest) +
		                            " NEES samples)");
	// N ε̄_k ~ χ²(3N) for a consistent filter (Bar-Shalom et al. §5.4.2): the two-sided 95 %
	// band of ε̄_k.
	const double N = static_cast<double>(m.runs);
	m.band_low = chiSquareQuantile(3 * N, 0.025) / N;
	m.band_high = chiSquareQuantile(3 * N, 0.975) / N;
	m.mean = meanOf(m.eps_bar);
	m.inside = m.mean >= m.band_low && m.mean <= m.band_high;
	const auto in = std::count_if(m.eps_bar.begin(), m.eps_bar.end(),
	                              [&](double e) { return e >= m.band_low && e <= m.band_high; });
	m.inside_share = double(in) / m.times;
	return m;
}
}  // namespace skidloc::eval
