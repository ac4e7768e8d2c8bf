#include <skidloc/eval/planar_track.h>
#include <skidloc/eval/time_offset.h>
#include <skidloc/io/errors.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace skidloc::eval
{
namespace
{
constexpr double kGrid = 0.01;  // [s]

/** The gyro's z rate on a uniform grid from imu.front().t, linearly interpolated; empty when
 *  the stamps do not span a sane, finite interval. */
std::vector<double> gyroGrid(const std::vector<estimation::ImuSample>& imu)
{
	const double t0 = imu.front().t, span = imu.back().t - t0;
	if (!std::isfinite(t0) || !std::isfinite(span) || !(span > 0) || span > 1e6) return {};
	const auto n = static_cast<std::size_t>(span / kGrid) + 1;
	std::vector<double> g;
	g.reserve(n);
	for (std::size_t m = 0, i = 0; m < n; ++m)
	{
		const double tm = t0 + m * kGrid;
		while (i + 1 < imu.size() && imu[i + 1].t < tm) ++i;
		const auto& a = imu[i];
		const auto& b = imu[std::min(i + 1, imu.size() - 1)];
		const double dt = b.t - a.t, u = dt > 0 ? std::clamp((tm - a.t) / dt, 0.0, 1.0) : 0.0;
		g.push_back((1 - u) * a.gyro_body.z() + u * b.gyro_body.z());
	}
	return g;
}

struct Pearson
{
	double n = 0, sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
	void add(double a, double b)
	{
		++n, sa += a, sb += b, saa += a * a, sbb += b * b, sab += a * b;
	}
	double varA() const { return n > 1 ? saa / n - (sa / n) * (sa / n) : 0.0; }
	double corr() const
	{
		const double va = varA(), vb = n > 1 ? sbb / n - (sb / n) * (sb / n) : 0.0;
		return va > 0 && vb > 0 ? (sab / n - sa / n * sb / n) / std::sqrt(va * vb) : NAN;
	}
};

/** The lag of the largest finite c[i] for |lag| in [lo, hi] grid steps (−1: none). */
int peak(const std::vector<double>& c, int lags, int lo, int hi)
{
	int best = -1;
	for (int i = 0; i < static_cast<int>(c.size()); ++i)
	{
		const int lag = std::abs(i - lags);
		if (lag >= lo && lag <= hi && std::isfinite(c[i]) && (best < 0 || c[i] > c[best])) best = i;
	}
	return best;
}

/** The parabola's vertex through c[i] and its neighbours, in grid steps from i. */
double refine(const std::vector<double>& c, int i)
{
	if (i <= 0 || i + 1 >= static_cast<int>(c.size()) || !std::isfinite(c[i - 1]) ||
	    !std::isfinite(c[i + 1]))
		return 0.0;
	const double den = c[i - 1] - 2 * c[i] + c[i + 1];
	return den < 0 ? std::clamp(0.5 * (c[i - 1] - c[i + 1]) / den, -0.5, 0.5) : 0.0;
}
}  // namespace

TimeOffset estimateTimeOffset(const std::vector<double>& t, const std::vector<double>& wz_ref,
                              const std::vector<estimation::ImuSample>& imu, double max_offset,
                              double search)
{
	if (t.size() != wz_ref.size())
		throw std::invalid_argument("estimateTimeOffset: times and yaw rates differ in length");
	TimeOffset r;
	if (imu.size() < 2 || t.size() < 100) return r;
	const auto g = gyroGrid(imu);
	if (g.empty()) return r;
	const double t0 = imu.front().t;
	// No lag beyond what the two series could overlap by.
	const double overlap = std::max(t.back() - t.front(), 0.0) + (imu.back().t - t0);
	const int lags = static_cast<int>(std::ceil(std::min(search, overlap) / kGrid));
	std::vector<double> c(2 * lags + 1, NAN), pairs(c.size(), 0);
	bool spread = false;
	for (int m = -lags; m <= lags; ++m)
	{
		Pearson p;
		for (std::size_t k = 0; k < t.size(); ++k)
		{
			const double idx = std::round((t[k] + m * kGrid - t0) / kGrid);
			if (idx >= 0 && idx < static_cast<double>(g.size()))
				p.add(wz_ref[k], g[static_cast<std::size_t>(idx)]);
		}
		pairs[m + lags] = p.n;
		if (p.n >= 100) c[m + lags] = p.corr();
		spread = spread || (p.n >= 100 && p.varA() >= 0.05 * 0.05);
	}
	// A lag that pairs few samples (near the ends) correlates by chance: left out.
	const double most = *std::max_element(pairs.begin(), pairs.end());
	double lowest = 0;
	for (std::size_t i = 0; i < c.size(); ++i)
		if (pairs[i] < 0.8 * most)
			c[i] = NAN;
		else if (std::isfinite(c[i]))
			lowest = std::min(lowest, c[i]);
	if (!spread) return r;
	const int within = static_cast<int>(std::floor(max_offset / kGrid + 1e-9));
	const int in = peak(c, lags, 0, within), out = peak(c, lags, within + 1, lags);
	if (out >= 0 && c[out] >= 0.5 && c[out] > -lowest)
		r.beyond_offset = (out - lags + refine(c, out)) * kGrid, r.beyond_correlation = c[out];
	if (in < 0 || c[in] < 0.5 || c[in] < -lowest) return r;
	r.offset = (in - lags + refine(c, in)) * kGrid;
	r.correlation = c[in];
	r.estimated = true;
	return r;
}

TimeOffset estimateReferenceClock(const std::vector<io::StampedPose>& reference,
                                  const std::vector<estimation::ImuSample>& imu, double max_offset,
                                  double search, double max_gap)
{
	if (reference.size() < 4 || imu.size() < 2) return {};
	const PlanarTrack ref(reference);
	const double h = 0.3, step = 0.05;
	std::vector<double> ts, wz;
	for (double t = std::max(ref.t.front(), imu.front().t);
	     t <= std::min(ref.t.back(), imu.back().t); t += step)
	{
		// no gap inside the window, then the local fit the slide labeller uses
		const auto lo = std::lower_bound(ref.t.begin(), ref.t.end(), t - h) - ref.t.begin();
		const auto hi = std::upper_bound(ref.t.begin(), ref.t.end(), t + h) - ref.t.begin();
		bool gap = false;
		for (auto i = lo + 1; i < hi; ++i) gap = gap || ref.t[i] - ref.t[i - 1] > max_gap;
		double f[7];
		if (gap || !ref.fit(t, h, f)) continue;
		ts.push_back(t), wz.push_back(f[5]);
	}
	return estimateTimeOffset(ts, wz, imu, max_offset, search);
}

TimeOffset referenceClock(const std::vector<io::StampedPose>& reference,
                          const std::vector<estimation::ImuSample>& imu, double given,
                          double max_offset, double max_gap, const std::string& name)
{
	if (std::isfinite(given))
	{
		TimeOffset r;
		r.offset = given, r.given = true;
		return r;
	}
	const auto c =
	    estimateReferenceClock(reference, imu, max_offset, std::max(10.0, 2 * max_offset), max_gap);
	if (c.beyond_correlation >= (c.estimated ? c.correlation : 0.0) + 0.1)
	{
		char m[300];
		std::snprintf(m, sizeof m,
		              ": its yaw rate follows the gyro's best with its stamps moved by %+.2f s "
		              "(correlation %.2f): another time base than the rawlog's, beyond "
		              "--max-time-offset %.2f s (--time-offset sets the shift)",
		              c.beyond_offset, c.beyond_correlation, max_offset);
		throw io::InputError(name + m);
	}
	return c;
}
}  // namespace skidloc::eval
