#include <skidloc/eval/trajectory_metrics.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace skidloc::eval
{
Alignment parseAlignment(const std::string& s)
{
	if (s == "none") return Alignment::None;
	if (s == "se2") return Alignment::SE2;
	if (s == "se3") return Alignment::SE3;
	throw std::invalid_argument("alignment must be none, se2 or se3, got '" + s + "'");
}

ErrorStats ErrorStats::of(std::vector<double> e)
{
	ErrorStats s;
	s.n = e.size();
	if (e.empty()) return s;
	double sum = 0, sum2 = 0;
	for (double x : e) sum += x, sum2 += x * x, s.max = std::max(s.max, x);
	s.mean = sum / e.size();
	s.rmse = std::sqrt(sum2 / e.size());
	std::nth_element(e.begin(), e.begin() + e.size() / 2, e.end());
	s.median = e[e.size() / 2];
	return s;
}

std::optional<io::StampedPose> interpolate(const std::vector<io::StampedPose>& est, double t)
{
	if (est.empty() || t < est.front().t || t > est.back().t) return std::nullopt;
	auto it = std::lower_bound(est.begin(), est.end(), t,
	                           [](const io::StampedPose& p, double x) { return p.t < x; });
	if (it == est.begin()) return *it;
	const auto& b = *it;
	const auto& a = *(it - 1);
	const double f = b.t > a.t ? (t - a.t) / (b.t - a.t) : 0.0;
	io::StampedPose p;
	p.t = t;
	p.position = a.position + f * (b.position - a.position);
	p.orientation = a.orientation.slerp(f, b.orientation);
	return p;
}

namespace
{
/** Rigid transform (R, t) minimising Σ|R e + t − g|² (Umeyama without scale). */
Eigen::Isometry3d alignRigid(const std::vector<Eigen::Vector3d>& g,
                             const std::vector<Eigen::Vector3d>& e, bool planar)
{
	Eigen::Vector3d mg = Eigen::Vector3d::Zero(), me = Eigen::Vector3d::Zero();
	for (std::size_t i = 0; i < g.size(); ++i) mg += g[i], me += e[i];
	mg /= g.size();
	me /= e.size();
	Eigen::Matrix3d Sig = Eigen::Matrix3d::Zero();
	for (std::size_t i = 0; i < g.size(); ++i) Sig += (g[i] - mg) * (e[i] - me).transpose();
	Eigen::Matrix3d R;
	if (planar)
	{
		const double th = std::atan2(Sig(1, 0) - Sig(0, 1), Sig(0, 0) + Sig(1, 1));
		R = Eigen::AngleAxisd(th, Eigen::Vector3d::UnitZ()).toRotationMatrix();
	}
	else
	{
		Eigen::JacobiSVD<Eigen::Matrix3d> svd(Sig, Eigen::ComputeFullU | Eigen::ComputeFullV);
		Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
		if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) D(2, 2) = -1;
		R = svd.matrixU() * D * svd.matrixV().transpose();
	}
	Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
	T.linear() = R;
	T.translation() = mg - R * me;
	if (planar) T.translation().z() = 0;
	return T;
}

Eigen::Isometry3d iso(const io::StampedPose& p)
{
	Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
	T.linear() = p.orientation.normalized().toRotationMatrix();
	T.translation() = p.position;
	return T;
}
}  // namespace

TrajectoryMetrics compareTrajectories(const std::vector<io::StampedPose>& gt,
                                      const std::vector<io::StampedPose>& est, Alignment align,
                                      double rpe_distance, bool planar)
{
	const auto norm = [planar](const Eigen::Vector3d& v)
	{ return planar ? v.head<2>().norm() : v.norm(); };
	// Matched pairs at the ground truth's times, or at the estimate's where it is much
	// sparser (e.g. icp-slam's path, one pose per scan): interpolating a 1 Hz estimate through
	// a turn would be an error of the interpolation, not of the estimate.
	std::vector<io::StampedPose> g, e;
	if (2 * est.size() < gt.size())
	{
		for (const auto& q : est)
			if (auto p = interpolate(gt, q.t)) g.push_back(*p), e.push_back(q);
	}
	else
		for (const auto& p : gt)
			if (auto q = interpolate(est, p.t)) g.push_back(p), e.push_back(*q);
	if (g.size() < 2)
		throw std::invalid_argument(
		    "estimate and ground truth share fewer than 2 times (check the time stamps)");
	if (align != Alignment::None)
	{
		std::vector<Eigen::Vector3d> pg, pe;
		for (std::size_t i = 0; i < g.size(); ++i)
			pg.push_back(g[i].position), pe.push_back(e[i].position);
		const Eigen::Isometry3d T = alignRigid(pg, pe, align == Alignment::SE2);
		for (auto& p : e)
		{
			p.position = T * p.position;
			p.orientation = Eigen::Quaterniond(T.linear()) * p.orientation;
		}
	}
	TrajectoryMetrics m;
	m.rpe_distance = rpe_distance;
	std::vector<double> ate, dist(g.size(), 0.0);
	for (std::size_t i = 0; i < g.size(); ++i)
	{
		ate.push_back(norm(g[i].position - e[i].position));
		if (i) dist[i] = dist[i - 1] + norm(g[i].position - g[i - 1].position);
	}
	m.ate = ErrorStats::of(ate);
	m.path_length = dist.back();
	m.final_error = ate.back();
	m.final_drift_percent = m.path_length > 0 ? 100.0 * m.final_error / m.path_length : 0.0;
	m.duration = g.back().t - g.front().t;

	std::vector<double> rpe;
	for (std::size_t i = 0, j = 0; i < g.size(); ++i)
	{
		while (j < g.size() && dist[j] - dist[i] < rpe_distance) ++j;
		if (j == g.size()) break;
		const Eigen::Vector3d dg = (iso(g[i]).inverse() * iso(g[j])).translation();
		const Eigen::Vector3d de = (iso(e[i]).inverse() * iso(e[j])).translation();
		rpe.push_back(norm(dg - de));
	}
	m.rpe = ErrorStats::of(rpe);
	return m;
}

}  // namespace skidloc::eval
