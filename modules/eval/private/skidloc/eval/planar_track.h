#pragma once
// A reference trajectory in the plane, as arrays: time, x, y and the yaw unwrapped (what the
// slide labeller and the effective-geometry estimate both walk along).

#include <skidloc/io/tum_writer.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <vector>

namespace skidloc::eval
{
/** The yaw of q, ZYX (the angle of the body's x axis in the plane, as eval::yawOf gives it up
 *  to rounding). */
inline double planarYaw(const Eigen::Quaterniond& q)
{
	return std::atan2(2 * (q.w() * q.z() + q.x() * q.y()), 1 - 2 * (q.y() * q.y() + q.z() * q.z()));
}

struct PlanarTrack
{
	std::vector<double> t, x, y, yaw;  ///< yaw unwrapped [rad]

	explicit PlanarTrack(const std::vector<io::StampedPose>& ref)
	{
		for (const auto& p : ref)
		{
			double a = planarYaw(p.orientation);
			if (!yaw.empty()) a = yaw.back() + std::remainder(a - yaw.back(), 2 * M_PI);
			t.push_back(p.t), x.push_back(p.position.x()), y.push_back(p.position.y()),
			    yaw.push_back(a);
		}
	}

	/** Local linear fit over ±h: position, yaw and their rates at `time`, and in out[6] the σ
	 *  of the fitted velocity from the positions' scatter about the line (σ_p √(1/Σ(t−t̄)²));
	 *  false with fewer than 4 samples or not spanning both sides. */
	bool fit(double time, double h, double out[7]) const
	{
		const auto lo = std::lower_bound(t.begin(), t.end(), time - h) - t.begin();
		const auto hi = std::upper_bound(t.begin(), t.end(), time + h) - t.begin();
		if (hi - lo < 4 || t[lo] > time || t[hi - 1] < time) return false;
		double st = 0, stt = 0, n = 0;
		for (auto i = lo; i < hi; ++i) st += t[i] - time, stt += (t[i] - time) * (t[i] - time), ++n;
		const double det = n * stt - st * st;
		if (det <= 1e-12) return false;
		const std::vector<double>* series[3] = {&x, &y, &yaw};
		for (int k = 0; k < 3; ++k)
		{
			double sv = 0, stv = 0;
			for (auto i = lo; i < hi; ++i)
				sv += (*series[k])[i], stv += (t[i] - time) * (*series[k])[i];
			out[k] = (stt * sv - st * stv) / det;    // value at `time`
			out[k + 3] = (n * stv - st * sv) / det;  // rate
		}
		double ss = 0;  // the positions' residuals about the fitted lines
		for (auto i = lo; i < hi; ++i)
			for (int k = 0; k < 2; ++k)
			{
				const double e = (*series[k])[i] - out[k] - out[k + 3] * (t[i] - time);
				ss += e * e;
			}
		const double var_p = ss / std::max(1.0, 2 * (n - 2));
		out[6] = std::sqrt(var_p * n / det);  // var(slope) = σ² n / (n Σt² − (Σt)²)
		return true;
	}
};
}  // namespace skidloc::eval
