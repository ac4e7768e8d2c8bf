#include <skidloc/io/errors.h>
#include <skidloc/recordings/recording_checks.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace skidloc::recordings
{
namespace
{
constexpr double kG = 9.80665;
constexpr double kRestGyro = 0.05;    ///< |ω_B| at rest is below this [rad/s]
constexpr double kMaxGyro = 35.0;     ///< 2000 °/s, the widest MEMS range [rad/s]
constexpr std::size_t kMinRest = 20;  ///< fewer rest samples: every sample is used

double median(std::vector<double> v)
{
	if (v.empty()) return 0;
	std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
	return v[v.size() / 2];
}

std::string format(const char* f, double a, double b = 0, double c = 0)
{
	char s[320];
	std::snprintf(s, sizeof s, f, a, b, c);
	return s;
}

/** The IMU samples taken at rest: slow gyro and, with wheel speeds, wheels stopped. */
std::vector<std::size_t> restSamples(const Recording& r)
{
	std::vector<std::size_t> rest;
	std::size_t w = 0;
	for (std::size_t i = 0; i < r.imu.size(); ++i)
	{
		const auto& s = r.imu[i];
		if (s.gyro.norm() > kRestGyro) continue;
		if (r.wheel_quantity == WheelQuantity::speed && !r.wheels.empty())
		{
			while (w + 1 < r.wheels.size() && r.wheels[w + 1].t <= s.t) ++w;
			if (r.wheels[w].left != 0 || r.wheels[w].right != 0) continue;
		}
		rest.push_back(i);
	}
	return rest;
}

void checkAccelerometer(const Recording& r, RecordingReport& rep)
{
	auto rest = restSamples(r);
	rep.rest_samples = rest.size();
	if (rest.size() < kMinRest)
	{
		rest.resize(r.imu.size());
		for (std::size_t i = 0; i < rest.size(); ++i) rest[i] = i;
		rep.rest_samples = 0;
	}
	std::vector<double> norm, z;
	for (auto i : rest) norm.push_back(r.imu[i].accel.norm()), z.push_back(r.imu[i].accel.z());
	rep.rest_accel = median(norm);
	rep.rest_accel_z = median(z);
	const std::string& src = r.imu_stats.source;
	const auto what = [&](const char* hint)
	{
		return src + ": |a| " + (rep.rest_samples ? "at rest" : "over the whole recording") +
		       format(" is %.3g m/s^2 (median of %.0f samples), far from g = 9.81: ",
		              rep.rest_accel, double(norm.size())) +
		       hint;
	};
	if (rep.rest_accel > 0.08 * kG && rep.rest_accel < 0.12 * kG)
		throw io::InputError(what("the accelerometer is in g (--accel-unit g)"));
	if (rep.rest_accel < 0.05 * kG)
		throw io::InputError(
		    what("gravity removed (linear acceleration)? skidloc needs the specific force"));
	if (rep.rest_accel < 0.8 * kG || rep.rest_accel > 1.2 * kG)
		throw io::InputError(what("unknown units (--accel-unit m/s2 or g)"));
	if (rep.rest_accel_z < -0.5 * kG)
		throw io::InputError(src + format(": a_z at rest is %.3g m/s^2: z points down (an FRD "
		                                  "IMU: --imu-frame frd)",
		                                  rep.rest_accel_z));
	if (std::abs(rep.rest_accel_z) < 0.5 * kG)
		throw io::InputError(src + format(": a_z at rest is %.3g m/s^2 of |a| = %.3g: the IMU's z "
		                                  "axis is not vertical (skidloc needs x forward, z up)",
		                                  rep.rest_accel_z, rep.rest_accel));
}

void checkOverlap(const std::string& what, const StreamTiming& s, const StreamTiming& imu)
{
	const double overlap = std::min(s.end, imu.end) - std::max(s.start, imu.start);
	if (overlap <= 0)
		throw io::InputError(
		    what +
		    format(": times %.3f to %.3f s do not overlap the IMU's (%.3f", s.start, s.end,
		           imu.start) +
		    format(" to %.3f s): a different time base (e.g. relative times against the epoch)",
		           imu.end));
}
}  // namespace

StreamTiming timingOf(const std::vector<double>& t)
{
	StreamTiming s;
	s.samples = t.size();
	if (t.empty()) return s;
	s.start = t.front(), s.end = t.back();
	std::vector<double> d;
	for (std::size_t i = 1; i < t.size(); ++i) d.push_back(t[i] - t[i - 1]);
	if (d.empty()) return s;
	s.median_interval = median(d);
	std::sort(d.begin(), d.end());
	s.p90_interval = d[std::min(d.size() - 1, std::size_t(0.9 * d.size()))];
	return s;
}

RecordingReport checkRecording(const Recording& r)
{
	if (r.imu.empty()) throw io::InputError(r.imu_stats.source + ": no IMU samples");
	if (r.wheels.size() < 2)
		throw io::InputError(r.wheel_stats.source + ": " + std::to_string(r.wheels.size()) +
		                     " wheel samples (a speed needs at least two)");
	RecordingReport rep;
	const auto times = [](const auto& v)
	{
		std::vector<double> t;
		t.reserve(v.size());
		for (const auto& s : v) t.push_back(s.t);
		return t;
	};
	rep.imu = timingOf(times(r.imu));
	rep.wheels = timingOf(times(r.wheels));
	rep.reference = timingOf(times(r.reference));
	double max_gyro = 0;
	for (const auto& s : r.imu) max_gyro = std::max(max_gyro, s.gyro.cwiseAbs().maxCoeff());
	if (max_gyro > kMaxGyro)
		throw io::InputError(r.imu_stats.source +
		                     format(": gyro rates up to %.4g rad/s, beyond any robot's: in deg/s "
		                            "(--gyro-unit deg/s)?",
		                            max_gyro));
	checkAccelerometer(r, rep);
	checkOverlap(r.wheel_stats.source, rep.wheels, rep.imu);
	if (!r.reference.empty()) checkOverlap(r.reference_stats.source, rep.reference, rep.imu);
	return rep;
}

nlohmann::ordered_json RecordingReport::toJson(const Recording& r) const
{
	const auto stream = [](const StreamTiming& t, const StreamStats& st)
	{
		nlohmann::ordered_json j;
		j["source"] = st.source;
		j["read"] = st.read;
		j["written"] = t.samples;
		j["rate_hz"] = t.rate();
		j["p90_interval_s"] = t.p90_interval;
		j["start"] = t.start;
		j["end"] = t.end;
		j["sample_and_hold"] = st.sample_and_hold;
		j["reordered"] = st.reordered;
		j["dropped"] = nlohmann::ordered_json::object();
		for (const auto& [k, n] : st.dropped) j["dropped"][k] = n;
		return j;
	};
	nlohmann::ordered_json j;
	j["imu"] = stream(imu, r.imu_stats);
	j["imu"]["rest_accel_norm"] = rest_accel;
	j["imu"]["rest_samples"] = rest_samples;
	j["wheels"] = stream(wheels, r.wheel_stats);
	if (!r.reference.empty()) j["reference"] = stream(reference, r.reference_stats);
	if (!r.clouds.empty()) j["point_clouds"] = r.clouds.size();
	j["warnings"] = r.warnings;
	return j;
}

}  // namespace skidloc::recordings
