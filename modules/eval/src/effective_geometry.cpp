#include <skidloc/eval/effective_geometry.h>
#include <skidloc/eval/planar_track.h>
#include <skidloc/eval/time_offset.h>

#include <algorithm>
#include <cmath>

namespace skidloc::eval
{
namespace
{
/** ∫ f over [a, b) of a piecewise-constant signal whose sample i holds over (t_i − dt_i, t_i]. */
template <class V, class F>
double integrate(const V& v, double a, double b, F&& f)
{
	double s = 0;
	auto it =
	    std::lower_bound(v.begin(), v.end(), a, [](const auto& x, double t) { return x.t < t; });
	for (; it != v.end(); ++it)
	{
		const double lo = std::max(a, it->t - it->dt), hi = std::min(b, it->t);
		if (hi > lo) s += f(*it) * (hi - lo);
		if (it->t - it->dt >= b) break;
	}
	return s;
}

struct Timed
{
	double t, dt, value;
};

/** The reference at time t (interpolated), or false when no sample is within max_gap. */
struct ReferenceTrack : PlanarTrack
{
	using PlanarTrack::PlanarTrack;

	bool at(double time, double max_gap, double out[3]) const
	{
		const auto it = std::lower_bound(t.begin(), t.end(), time);
		if (it == t.begin() || it == t.end()) return false;
		const std::size_t i = std::size_t(it - t.begin());
		if (t[i] - t[i - 1] > max_gap) return false;
		const double f = (time - t[i - 1]) / (t[i] - t[i - 1]);
		out[0] = x[i - 1] + f * (x[i] - x[i - 1]);
		out[1] = y[i - 1] + f * (y[i] - y[i - 1]);
		out[2] = yaw[i - 1] + f * (yaw[i] - yaw[i - 1]);
		return true;
	}
	/** The fastest the reference moves between its samples in [a, b] [m/s]. */
	double maxSpeed(double a, double b) const
	{
		double v = 0;
		for (auto i = std::size_t(std::lower_bound(t.begin(), t.end(), a) - t.begin());
		     i + 1 < t.size() && t[i] < b; ++i)
			v = std::max(v, std::hypot(x[i + 1] - x[i], y[i + 1] - y[i]) / (t[i + 1] - t[i]));
		return v;
	}
};

/** Least squares ratio Σ n d / Σ d² with the spread of the single ratios n/d. */
struct Ratio
{
	double nd = 0, dd = 0;
	std::vector<double> single;
	void add(double n, double d) { nd += n * d, dd += d * d, single.push_back(n / d); }
	GeometryEstimate result() const
	{
		GeometryEstimate g;
		g.windows = single.size();
		if (single.empty()) return g;
		g.value = nd / dd;
		auto s = single;
		std::sort(s.begin(), s.end());
		g.p10 = s[std::size_t(0.1 * (s.size() - 1))];
		g.p90 = s[std::size_t(0.9 * (s.size() - 1))];
		return g;
	}
};
}  // namespace

EffectiveGeometry effectiveGeometry(const std::vector<estimation::ImuSample>& imu,
                                    const std::vector<estimation::WheelSpeedSample>& wheels,
                                    const std::vector<io::StampedPose>& reference,
                                    const io::RobotConfig& robot, const GeometryOptions& o)
{
	EffectiveGeometry g;
	if (imu.size() < 2 || wheels.empty()) return g;
	// The IMU's samples as intervals (a sample describes the interval ending at its stamp).
	std::vector<Timed> rate;
	for (std::size_t i = 1; i < imu.size(); ++i)
		rate.push_back({imu[i].t, imu[i].t - imu[i - 1].t, imu[i].gyro_body.z()});
	// The reference on the IMU's clock (a latency of up to max_time_offset taken out).
	g.reference_clock =
	    estimateReferenceClock(reference, imu, o.max_time_offset, o.max_time_offset, o.max_gap);
	auto moved = reference;
	for (auto& p : moved) p.t += g.reference_clock.offset;
	const ReferenceTrack ref(moved);
	const double r = robot.wheel_radius;
	Ratio gyro, ref_w, ref_r;
	const double start = std::max(imu.front().t, wheels.front().t - wheels.front().dt);
	const double end = std::min(imu.back().t, wheels.back().t);
	for (double a = start; a + o.window <= end; a += o.window)
	{
		const double b = a + o.window;
		const double D =
		    integrate(wheels, a, b, [&](const auto& w) { return r * (w.omega_r - w.omega_l); });
		const double A =
		    integrate(wheels, a, b, [](const auto& w) { return 0.5 * (w.omega_l + w.omega_r); });
		const double Y = integrate(rate, a, b, [](const Timed& s) { return s.value; });
		if (std::abs(Y) >= o.min_turn) gyro.add(D, Y);
		if (reference.empty()) continue;
		double pa[3], pb[3];
		if (!ref.at(a, o.max_gap, pa) || !ref.at(b, o.max_gap, pb) ||
		    ref.maxSpeed(a, b) > o.max_speed)
		{
			++g.skipped_windows;
			continue;
		}
		const double Yr = pb[2] - pa[2];
		if (std::abs(Yr) >= o.min_turn) ref_w.add(D, Yr);
		const double heading = 0.5 * (pa[2] + pb[2]);
		const double s = (pb[0] - pa[0]) * std::cos(heading) + (pb[1] - pa[1]) * std::sin(heading);
		if (std::abs(Yr) <= o.max_straight && std::abs(A) >= o.min_roll) ref_r.add(s, A);
	}
	g.track_width_gyro = gyro.result();
	g.track_width_reference = ref_w.result();
	g.wheel_radius_reference = ref_r.result();
	return g;
}

}  // namespace skidloc::eval
