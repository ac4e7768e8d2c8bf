#include <skidloc/eval/planar_track.h>
#include <skidloc/eval/slide_labeller.h>
#include <skidloc/eval/time_offset.h>
#include <skidloc/io/errors.h>
#include <skidloc/kinematics/s_model_fit.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace skidloc::eval
{
namespace
{
double median(std::vector<double> v)
{
	if (v.empty()) return 0;
	std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
	return v[v.size() / 2];
}

std::string fmt(const char* f, double a, double b = 0)
{
	char s[300];
	std::snprintf(s, sizeof s, f, a, b);
	return s;
}

/** The reference as arrays (yaw unwrapped) with its bad stretches marked. */
struct Track : PlanarTrack
{
	std::vector<Interval> bad;  ///< gaps and jumps, widened by the smoothing

	Track(const std::vector<io::StampedPose>& ref, const SlideLabelOptions& o, SlideLabels& l)
	    : PlanarTrack(ref)
	{
		bool was_jump = false;
		for (std::size_t i = 1; i < t.size(); ++i)
		{
			const double dt = t[i] - t[i - 1];
			const bool gap = dt > o.max_gap;
			// a jump moves further than timing jitter can explain: beyond max_jump, faster
			// than max_speed (two stamps 10 ms apart by jitter are no jump)
			const double step = std::hypot(x[i] - x[i - 1], y[i] - y[i - 1]);
			const bool jump = !gap && step > o.max_jump && step > o.max_speed * dt;
			const bool continues = jump && was_jump;  // one jump over several samples
			was_jump = jump;
			if (!gap && !jump) continue;
			if (!continues) ++(gap ? l.gaps : l.jumps);
			bad.push_back({t[i - 1] - o.smoothing, t[i] + o.smoothing, gap ? "gap" : "jump", ""});
		}
		mergeBad();
	}

	/** Jumps spread over a few samples (an ICP relocalisation of 0.3–1 m in 0.2 s): the
	 *  reference's displacement over 0.3 s off what the wheels roll along its heading by more
	 *  than max_jump. */
	void markSlowJumps(const std::vector<estimation::WheelSpeedSample>& wheels, double r,
	                   const SlideLabelOptions& o, SlideLabels& l)
	{
		bool in_jump = false;
		for (std::size_t i = 1, j = 0; i < t.size(); ++i)
		{
			while (j + 1 < i && t[i] - t[j] > 0.3) ++j;
			double rolled = 0;  // ∫ r ω̄ dt over [t_j, t_i], signed
			auto it = std::upper_bound(wheels.begin(), wheels.end(), t[j],
			                           [](double time, const auto& s) { return time < s.t; });
			for (; it != wheels.end() && it->t - it->dt < t[i]; ++it)
			{
				const double lo = std::max(t[j], it->t - it->dt), hi = std::min(t[i], it->t);
				if (hi > lo) rolled += r * 0.5 * (it->omega_l + it->omega_r) * (hi - lo);
			}
			// the displacement the wheels predict, along the heading (a slide adds centimetres)
			const double h = 0.5 * (yaw[i] + yaw[j]);
			const double ex = x[i] - x[j] - rolled * std::cos(h),
			             ey = y[i] - y[j] - rolled * std::sin(h);
			const bool jump = std::hypot(ex, ey) > o.max_jump;
			if (jump && !in_jump && !isBad(t[i])) ++l.jumps;  // not one found by its speed
			if (jump) bad.push_back({t[j] - o.smoothing, t[i] + o.smoothing, "jump", ""});
			in_jump = jump;
		}
		mergeBad();
	}

	void mergeBad()
	{
		std::sort(bad.begin(), bad.end(),
		          [](const Interval& a, const Interval& b) { return a.start < b.start; });
		std::vector<Interval> merged;
		for (const auto& b : bad)
			if (!merged.empty() && b.start <= merged.back().end)
				merged.back().end = std::max(merged.back().end, b.end);
			else
				merged.push_back(b);
		bad = merged;
	}

	/** The heading is the direction of travel (a skid-steered robot's lateral velocity is a
	 *  small part of its speed; forward or backward alike), over steps of 0.5 s or more. */
	void checkHeading(const std::string& name) const
	{
		std::vector<double> err;
		for (std::size_t i = 1, j = 0; i < t.size(); ++i)
		{
			if (t[i] - t[j] < 0.5) continue;
			const double dx = x[i] - x[j], dy = y[i] - y[j], h = 0.5 * (yaw[i] + yaw[j]);
			if (std::hypot(dx, dy) > 0.3 * (t[i] - t[j]) && t[i] - t[j] < 1.0)
			{
				const double fwd = dx * std::cos(h) + dy * std::sin(h);
				const double side = -dx * std::sin(h) + dy * std::cos(h);
				err.push_back(std::abs(std::atan2(side, std::abs(fwd))));
			}
			j = i;
		}
		if (err.size() < 20) return;
		const double m = median(err);
		if (m > 20 * M_PI / 180)
			throw io::InputError(name + fmt(": the reference's heading is %.0f deg from its "
			                                "direction of travel (median while moving): not the "
			                                "robot's body frame (x forward)",
			                                m * 180 / M_PI));
	}

	bool isBad(double time) const
	{
		for (const auto& b : bad)
			if (time >= b.start && time <= b.end) return true;
		return false;
	}
};

/** The latest wheel sample at time t (nullptr before the first or after a 0.5 s silence). */
const estimation::WheelSpeedSample* wheelsAt(const std::vector<estimation::WheelSpeedSample>& w,
                                             double t)
{
	auto it =
	    std::upper_bound(w.begin(), w.end(), t, [](double x, const auto& s) { return x < s.t; });
	if (it == w.begin()) return nullptr;
	--it;
	return t - it->t <= 0.5 ? &*it : nullptr;
}

double gyroAt(const std::vector<estimation::ImuSample>& imu, double t)
{
	auto it = std::lower_bound(imu.begin(), imu.end(), t,
	                           [](const auto& s, double x) { return s.t < x; });
	if (it == imu.end()) return NAN;
	return it->gyro_body.z();
}

/** The reference's yaw rate follows the gyro's (least-squares slope near 1). */
void checkFrame(const std::vector<double>& wz_ref, const std::vector<double>& wz_gyro,
                const std::string& name, SlideLabels& l)
{
	double num = 0, den = 0;
	for (std::size_t i = 0; i < wz_ref.size(); ++i)
		if (std::isfinite(wz_gyro[i]) && std::abs(wz_gyro[i]) > 0.1)
			num += wz_ref[i] * wz_gyro[i], den += wz_gyro[i] * wz_gyro[i];
	if (den > 0)
	{
		l.yaw_rate_slope = num / den;
		if (l.yaw_rate_slope < 0.7 || l.yaw_rate_slope > 1.3)
			throw io::InputError(
			    name + fmt(": the reference's yaw rate is %.2f times the gyro's: another frame "
			               "than the robot's (z down? the axes of a sensor?), or another time base",
			               l.yaw_rate_slope));
	}
}

/** The span the reference and the wheels share; none is another time base. */
std::pair<double, double> overlapOf(const std::vector<io::StampedPose>& ref,
                                    const std::vector<estimation::WheelSpeedSample>& wheels,
                                    const std::string& name)
{
	const double a = std::max(ref.front().t, wheels.front().t),
	             b = std::min(ref.back().t, wheels.back().t);
	if (b <= a)
		throw io::InputError(
		    name +
		    fmt(": its times (%.3f to %.3f s) do not overlap the ", ref.front().t, ref.back().t) +
		    fmt("rawlog's (%.3f to %.3f s): another time base", wheels.front().t, wheels.back().t));
	return {a, b};
}

/** The reference with its stamps on the rawlog's clock (time_offset.h), the shift in l. */
std::vector<io::StampedPose> onRawlogClock(const std::vector<io::StampedPose>& reference,
                                           const std::vector<estimation::ImuSample>& imu,
                                           const SlideLabelOptions& o, const std::string& name,
                                           SlideLabels& l)
{
	const TimeOffset clock =
	    referenceClock(reference, imu, o.time_offset, o.max_time_offset, o.max_gap, name);
	l.time_offset = clock.offset;
	l.time_offset_correlation = clock.correlation;
	l.time_offset_source = clock.source();
	auto ref = reference;
	for (auto& p : ref) p.t += clock.offset;
	return ref;
}

/** One time step of the labeller: the reference's body velocities against the wheels' γ. */
struct Row
{
	double t, lateral, gamma, vx, wz;
	bool ok;           ///< a valid step (reference fitted, wheels there, not a bad stretch)
	double model = 0;  ///< the lateral velocity the kinematics allow, −Ŝ(γ) ψ̇ [m/s]
};

/** Slides of `rows` into l.slides, l.sliding_time and l.labelled_time. */
void labelRows(const std::vector<Row>& rows, const SlideLabelOptions& o, SlideLabels& l)
{
	// Slides: |lateral − model| beyond the margin while moving, for min_duration, merged.
	std::vector<Interval> raw;
	for (const auto& r : rows)
	{
		const bool sliding =
		    r.ok && std::abs(r.vx) >= o.min_speed && std::abs(r.lateral - r.model) > l.margin_used;
		if (sliding && !raw.empty() && r.t - raw.back().end <= o.step * 1.5)
			raw.back().end = r.t;
		else if (sliding)
			raw.push_back({r.t, r.t, "slide", ""});
		if (r.ok) l.labelled_time += o.step;
	}
	// Exceedances shorter than min_duration are no slide; those left closer than merge_gap are
	// one.
	for (const auto& s : raw)
	{
		if (s.end - s.start < o.min_duration) continue;
		if (!l.slides.empty() && s.start - l.slides.back().end < o.merge_gap)
			l.slides.back().end = s.end;
		else
			l.slides.push_back(s);
	}
	for (const auto& s : l.slides) l.sliding_time += s.end - s.start;
}

/** Ŝ(γ) of (10) fitted to the reference's turning samples (|ψ̇| ≥ 0.3 rad/s, moving),
 *  twice more without those beyond the margin (the slides); a constant S (their median) when
 *  the turns are too alike for (10)'s slope or the fit leaves the wheelbase. */
template <class Rows>
Kinematics fitKinematics(const Rows& rows, const io::RobotConfig& robot, double margin,
                         double min_speed)
{
	Kinematics k{robot.s_model, NAN, "robot.yaml's s_model (too little turning to fit)"};
	for (int pass = 0; pass < 3; ++pass)
	{
		std::vector<kinematics::SSample> samples;
		std::vector<double> s;
		for (const auto& r : rows)
		{
			if (!r.ok || std::abs(r.wz) < 0.3 || std::abs(r.vx) < min_speed) continue;
			if (pass > 0 && std::abs(r.lateral + k(r.gamma) * r.wz) > margin) continue;
			samples.push_back({r.gamma, -r.lateral / r.wz});
			s.push_back(-r.lateral / r.wz);
		}
		if (samples.size() < 20) return k;
		k = {robot.s_model, median(s), "a constant S, the median of the reference's turns"};
		try
		{
			const auto f = kinematics::fitSModel(samples, robot.s_model.a1);
			const double s0 = f.model(0.0), s1 = f.model(1.0);
			if (f.model.a2 >= 0 && s0 > 0 && s1 > 0 && s0 < robot.wheelbase && s1 < robot.wheelbase)
				k = {f.model, NAN, "eq. (10) fitted to the reference's turns"};
		}
		catch (const std::invalid_argument&)
		{
		}
	}
	return k;
}
}  // namespace

SlideLabels labelSlides(const std::vector<io::StampedPose>& reference,
                        const std::vector<estimation::ImuSample>& imu,
                        const std::vector<estimation::WheelSpeedSample>& wheels,
                        const io::RobotConfig& robot, const SlideLabelOptions& o,
                        const std::string& name)
{
	SlideLabels l;
	if (reference.size() < 4) throw io::InputError(name + ": fewer than 4 reference poses");
	if (wheels.empty()) throw io::InputError(name + ": no wheel data to compare it with");
	overlapOf(reference, wheels, name);  // no overlap at all: an error before anything else
	const auto ref = onRawlogClock(reference, imu, o, name, l);
	const auto [t0, t1] = overlapOf(ref, wheels, name);
	Track tr(ref, o, l);
	tr.checkHeading(name);  // before the jumps: a turned frame would make every window one
	tr.markSlowJumps(wheels, robot.wheel_radius, o, l);
	std::vector<Row> rows;
	std::vector<double> wz_ref, wz_gyro, fit_sd;
	for (double t = t0; t <= t1; t += o.step)
	{
		double f[7];
		const auto* w = wheelsAt(wheels, t);
		if (tr.isBad(t) || !w || !tr.fit(t, o.smoothing, f))
		{
			rows.push_back({t, 0, 0, 0, 0, false});
			continue;
		}
		const double c = std::cos(f[2]), s = std::sin(f[2]);
		const double vx = c * f[3] + s * f[4], vy = -s * f[3] + c * f[4], wz = f[5];
		const double sum = w->omega_l + w->omega_r;
		// eq. (9) with no slip: γ = (ω_L − ω_R)/(ω_L + ω_R); eq. (10), (3): v_Gy = −Ŝ ψ̇
		const double gamma =
		    std::abs(sum) > 1e-6 ? std::clamp((w->omega_l - w->omega_r) / sum, -1.0, 1.0) : 0.0;
		rows.push_back({t, vy, gamma, vx, wz, true});
		fit_sd.push_back(f[6]);
		wz_ref.push_back(wz), wz_gyro.push_back(gyroAt(imu, t));
	}
	checkFrame(wz_ref, wz_gyro, name, l);
	// The kinematics: robot.yaml's Ŝ(γ), or (10) fitted to the reference's own turns with the
	// slides left out (fitKinematics). The reference's noise (jitter of its stamps, ICP) is the
	// robust spread of the lateral velocity about the model while moving (slides are few), and
	// the margin at least noise_factor times it; the fit is made again with that margin.
	const auto kinematicsWith = [&](double margin)
	{
		return o.fit_kinematics ? fitKinematics(rows, robot, margin, o.min_speed)
		                        : Kinematics{robot.s_model, NAN, "robot.yaml's s_model"};
	};
	l.model = kinematicsWith(o.margin);
	// The reference's noise: the median σ of the fitted velocity from its positions' scatter
	// about each local fit (stamp jitter, ICP or vision noise; slides are no scatter).
	l.noise_std = median(fit_sd);
	l.margin_used = std::max(o.margin, o.noise_factor * l.noise_std);
	if (l.margin_used > o.margin) l.model = kinematicsWith(l.margin_used);
	for (auto& r : rows) r.model = -l.model(r.gamma) * r.wz;
	labelRows(rows, o, l);
	for (const auto& b : tr.bad)
	{
		const Interval clipped{std::max(b.start, t0), std::min(b.end, t1), b.cause, ""};
		if (clipped.end > clipped.start)
			l.skipped.push_back(clipped), l.skipped_time += clipped.end - clipped.start;
	}
	return l;
}

}  // namespace skidloc::eval
