#include <skidloc/eval/time_offset.h>

#include <algorithm>

namespace skidloc::eval
{
namespace
{
constexpr double kGrid = 0.01;  // [s]

/** The gyro's z rate on a uniform grid from imu.front().t, linearly interpolated. */
std::vector<double> gyroGrid(const std::vector<estimation::ImuSample>& imu)
{
	std::vector<double> g;
	const double t0 = imu.front().t;
	const auto n = static_cast<std::size_t>((imu.back().t - t0) / kGrid) + 1;
	g.reserve(n);
	for (std::size_t m = 0, i = 0; m < n; ++m)
	{
		const double tm = t0 + m * kGrid;
		while (i + 1 < imu.size() && imu[i + 1].t < tm) ++i;
		const auto& a = imu[i];
		const auto& b = imu[std::min(i + 1, imu.size() - 1)];
		const double span = b.t - a.t, u = span > 0 ? std::clamp((tm - a.t) / span, 0.0, 1.0) : 0;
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
}  // namespace

TimeOffset estimateTimeOffset(const std::vector<double>& t, const std::vector<double>& wz_ref,
                              const std::vector<estimation::ImuSample>& imu, double search)
{
	TimeOffset r;
	if (imu.size() < 2 || t.size() < 100) return r;
	const auto g = gyroGrid(imu);
	const double t0 = imu.front().t;
	const int lags = static_cast<int>(std::ceil(search / kGrid));
	std::vector<double> c(2 * lags + 1, NAN);
	bool spread = false;
	for (int m = -lags; m <= lags; ++m)
	{
		Pearson p;
		for (std::size_t k = 0; k < t.size(); ++k)
		{
			const double idx = std::round((t[k] + m * kGrid - t0) / kGrid);
			if (idx < 0 || idx >= static_cast<double>(g.size())) continue;
			p.add(wz_ref[k], g[static_cast<std::size_t>(idx)]);
		}
		if (p.n >= 100) c[m + lags] = p.corr();
		spread = spread || (p.n >= 100 && p.varA() >= 0.05 * 0.05);
	}
	int best = -1;
	for (int i = 0; i < static_cast<int>(c.size()); ++i)
		if (std::isfinite(c[i]) && (best < 0 || c[i] > c[best])) best = i;
	if (best < 0 || !spread || c[best] < 0.5) return r;
	double frac = 0;  // the parabola through the peak and its neighbours
	if (best > 0 && best + 1 < static_cast<int>(c.size()) && std::isfinite(c[best - 1]) &&
	    std::isfinite(c[best + 1]))
	{
		const double den = c[best - 1] - 2 * c[best] + c[best + 1];
		if (den < 0) frac = std::clamp(0.5 * (c[best - 1] - c[best + 1]) / den, -0.5, 0.5);
	}
	r.offset = (best - lags + frac) * kGrid;
	r.correlation = c[best];
	r.estimated = true;
	return r;
}
}  // namespace skidloc::eval
