#include <skidloc/eval/pose_error.h>
#include <skidloc/eval/trajectory_metrics.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace skidloc::eval
{
namespace
{
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const char* kCovColumns[6] = {"var_x", "var_y", "var_yaw", "cov_xy", "cov_x_yaw", "cov_y_yaw"};

double wrap(double a)
{
	return std::remainder(a, 2 * M_PI);
}
}  // namespace

bool hasPoseCovariance(const io::CsvTable& states)
{
	return std::all_of(std::begin(kCovColumns), std::end(kCovColumns),
	                   [&](const char* c) { return states.has(c); });
}

std::vector<PoseError> poseErrors(const io::CsvTable& est, const io::CsvTable& tru)
{
	const auto te = est.numbers("t"), x = est.numbers("x"), y = est.numbers("y"),
	           yaw = est.numbers("yaw");
	const auto tt = tru.numbers("t"), tx = tru.numbers("x"), ty = tru.numbers("y"),
	           tyaw = tru.numbers("yaw");
	std::vector<std::vector<double>> cov;  // var_x, var_y, var_yaw, cov_xy, cov_x_yaw, cov_y_yaw
	if (hasPoseCovariance(est))
		for (const char* c : kCovColumns) cov.push_back(est.numbers(c));
	std::vector<PoseError> out;
	if (tt.empty()) return out;
	// The truth's first pose is the estimate's origin: p_est_frame = R(−ψ0)(p − p0), ψ − ψ0.
	const Eigen::Rotation2Dd R0_inv(-tyaw.front());
	const Eigen::Vector2d p0(tx.front(), ty.front());
	out.reserve(te.size());
	for (std::size_t i = 0; i < te.size(); ++i)
	{
		const auto it = std::lower_bound(tt.begin(), tt.end(), te[i] - 1e-3);
		if (it == tt.end() || std::abs(*it - te[i]) > 1e-3) continue;
		const std::size_t k = it - tt.begin();
		const Eigen::Vector2d p = R0_inv * (Eigen::Vector2d(tx[k], ty[k]) - p0);
		PoseError s;
		s.t = te[i];
		s.e << p.x() - x[i], p.y() - y[i], wrap(tyaw[k] - tyaw.front() - yaw[i]);
		s.P.setConstant(kNaN);
		if (!cov.empty())
			s.P << cov[0][i], cov[3][i], cov[4][i],  //
			    cov[3][i], cov[1][i], cov[5][i],     //
			    cov[4][i], cov[5][i], cov[2][i];
		out.push_back(s);
	}
	return out;
}

double yawOf(const Eigen::Quaterniond& q)
{
	const Eigen::Vector3d x = q.normalized() * Eigen::Vector3d::UnitX();
	return std::atan2(x.y(), x.x());
}

std::vector<PoseError> poseErrors(const std::vector<io::StampedPose>& gt,
                                  const std::vector<io::StampedPose>& est)
{
	std::vector<PoseError> out;
	for (const auto& g : gt)
	{
		const auto q = interpolate(est, g.t);
		if (!q) continue;
		PoseError s;
		s.t = g.t;
		s.e << g.position.x() - q->position.x(), g.position.y() - q->position.y(),
		    wrap(yawOf(g.orientation) - yawOf(q->orientation));
		s.P.setConstant(kNaN);
		out.push_back(s);
	}
	return out;
}
}  // namespace skidloc::eval
