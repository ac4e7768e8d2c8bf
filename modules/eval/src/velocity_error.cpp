#include <skidloc/eval/velocity_error.h>
#include <skidloc/io/atomic_file.h>
#include <skidloc/io/csv_table.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace skidloc::eval
{
namespace
{
/** One row of states.csv with the truth at the same time. */
struct Row
{
	double t, yaw, v_x, v_y, yaw_rate, a_x, a_y, dt;
	Eigen::Matrix3d G;  ///< C_B0ᵀ W2, columns v_Bx, v_By, v_Bz
	double true_yaw, true_v_x, true_v_y;
};

std::vector<Row> matchRows(const io::CsvTable& est, const io::CsvTable& tru)
{
	const auto te = est.numbers("t"), yaw = est.numbers("yaw"), vx = est.numbers("v_x"),
	           vy = est.numbers("v_y"), wz = est.numbers("yaw_rate");
	const auto ax = est.numbers("a_x"), ay = est.numbers("a_y"), dt = est.numbers("dt");
	std::vector<std::vector<double>> g(9);
	for (int k = 0; k < 9; ++k)
		g[k] = est.numbers("g_" + std::to_string(k / 3) + std::to_string(k % 3));
	const auto tt = tru.numbers("t"), tyaw = tru.numbers("yaw"), tvx = tru.numbers("v_x"),
	           tvy = tru.numbers("v_y");
	std::vector<Row> rows;
	rows.reserve(te.size());
	for (std::size_t i = 0; i < te.size(); ++i)
	{
		const auto it = std::lower_bound(tt.begin(), tt.end(), te[i] - 1e-3);
		if (it == tt.end() || std::abs(*it - te[i]) > 1e-3) continue;
		const std::size_t k = it - tt.begin();
		Row r{te[i], yaw[i], vx[i], vy[i], wz[i], ax[i], ay[i], dt[i], {}, tyaw[k], tvx[k], tvy[k]};
		for (int c = 0; c < 9; ++c) r.G(c / 3, c % 3) = std::isfinite(g[c][i]) ? g[c][i] : 0.0;
		rows.push_back(r);
	}
	return rows;
}

double wrap(double a)
{
	return std::remainder(a, 2 * M_PI);
}

Eigen::Matrix3d rotZ(double a)
{
	Eigen::Matrix3d R;
	R << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
	return R;
}

/** C_B0(ψ̂)ᵀ [C_B0(ψ) − C_B0(ψ̂)] a = (R(Δψ) − I) a, or its first order Δψ (−a_y, a_x, 0). */
Eigen::Vector3d yawTerm(const VelocityErrorModel& m, double dpsi, const Eigen::Vector3d& a)
{
	if (m.exact_rotation) return (rotZ(dpsi) - Eigen::Matrix3d::Identity()) * a;
	return dpsi * Eigen::Vector3d(-a.y(), a.x(), 0);
}

/** v_B − v̂_B less C_B0(ψ̂)ᵀ e_V: (I − R(Δψ)) v̂_B, or its first order Δψ (v_By, −v_Bx, 0),
 *  the H_Θ e_Θ of (21)–(22). */
Eigen::Vector3d frameTerm(const VelocityErrorModel& m, double dpsi, const Eigen::Vector3d& v)
{
	if (m.exact_rotation) return (Eigen::Matrix3d::Identity() - rotZ(dpsi)) * v;
	return dpsi * Eigen::Vector3d(v.y(), -v.x(), 0);
}

/** One step k of (23)–(24): e = C_B0(ψ̂)ᵀ e_V goes from (k−1|k−1) to (k|k). */
void step(const VelocityErrorModel& m, const Row& r, const Row* prev, Eigen::Vector3d& e)
{
	if ((prev || !m.pre_update) && std::isfinite(r.dt))
	{
		// (23) derived: e_V(k|k−1) = e_V(k−1|k−1) + ΔT [C(Θ) − C(Θ̂)] A_B, with the attitude
		// and specific force of the sample the filter's step k integrated.
		const Row& src = m.pre_update ? *prev : r;
		const Eigen::Vector3d a(src.a_x, src.a_y, 0);
		if (std::isfinite(a.x()) && std::isfinite(a.y()))
			e += m.yaw_sign * r.dt * yawTerm(m, wrap(src.true_yaw - src.yaw), a);
		// e is expressed in the estimated body frame, which turns by Δψ̂ over the step.
		if (m.frame_rotation && prev) e = rotZ(-wrap(r.yaw - prev->yaw)) * e;
	}
	// (24): the innovations are ν = e + H_Θ e_Θ; each update removes G·ν from e.
	const double yaw_prior = m.pre_update && prev && std::isfinite(r.dt)
	                             ? prev->yaw + r.dt * prev->yaw_rate  // ψ̂(k|k−1)
	                             : r.yaw;
	const Eigen::Vector3d v(r.v_x, r.v_y, 0);
	const Eigen::Vector3d h = frameTerm(m, wrap(r.true_yaw - yaw_prior), v);
	if (!m.sequential)
	{
		e = (Eigen::Matrix3d::Identity() - r.G) * e - r.G * h;
		return;
	}
	for (int axis : {2, 0, 1})  // v_Bz (5), v_Bx (6), v_By (8): SlipAwareEKF's order
		if (!r.G.col(axis).isZero()) e -= r.G.col(axis) * (e + h)(axis);
}
}  // namespace

VelocityErrorModel VelocityErrorModel::printed()
{
	return {-1.0, false, false, false, false};
}

VelocityErrorModel VelocityErrorModel::parse(const std::string& spec)
{
	if (spec == "derived") return {};
	const std::string prefix = "printed";
	if (spec.rfind(prefix, 0) != 0)
		throw std::invalid_argument("velocity-error model '" + spec +
		                            "': expected derived, printed or printed+LIST");
	VelocityErrorModel m = printed();
	if (spec.size() == prefix.size()) return m;
	if (spec[prefix.size()] != '+')
		throw std::invalid_argument("velocity-error model '" + spec + "': expected printed+LIST");
	std::stringstream list(spec.substr(prefix.size() + 1));
	for (std::string w; std::getline(list, w, ',');)
	{
		if (w == "sign")
			m.yaw_sign = 1.0;
		else if (w == "exact")
			m.exact_rotation = true;
		else if (w == "rotation")
			m.frame_rotation = true;
		else if (w == "sequential")
			m.sequential = true;
		else if (w == "pre_update")
			m.pre_update = true;
		else
			throw std::invalid_argument("velocity-error model '" + spec +
			                            "': unknown correction '" + w +
			                            "' (sign, exact, rotation, sequential, pre_update)");
	}
	return m;
}

double correlation(const std::vector<double>& a, const std::vector<double>& b)
{
	const std::size_t n = std::min(a.size(), b.size());
	if (n < 2) return 0.0;
	double ma = 0, mb = 0;
	for (std::size_t i = 0; i < n; ++i) ma += a[i], mb += b[i];
	ma /= n, mb /= n;
	double sab = 0, saa = 0, sbb = 0;
	for (std::size_t i = 0; i < n; ++i)
	{
		sab += (a[i] - ma) * (b[i] - mb);
		saa += (a[i] - ma) * (a[i] - ma);
		sbb += (b[i] - mb) * (b[i] - mb);
	}
	return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

VelocityErrorFrame parseVelocityErrorFrame(const std::string& name)
{
	if (name == "inertial") return VelocityErrorFrame::inertial;
	if (name == "body") return VelocityErrorFrame::body;
	throw std::invalid_argument("velocity-error frame '" + name + "': expected inertial or body");
}

VelocityErrorSeries predictVelocityErrors(const std::string& states_csv,
                                          const std::string& truth_csv,
                                          const VelocityErrorModel& model, VelocityErrorFrame frame)
{
	return predictVelocityErrors(io::CsvTable::read(states_csv), io::CsvTable::read(truth_csv),
	                             model, frame);
}

VelocityErrorSeries predictVelocityErrors(const io::CsvTable& est, const io::CsvTable& tru,
                                          const VelocityErrorModel& m, VelocityErrorFrame frame)
{
	const std::vector<Row> rows = matchRows(est, tru);
	VelocityErrorSeries s;
	Eigen::Vector3d e = Eigen::Vector3d::Zero();  // e_v(k−1|k−1); the run starts at rest, known
	std::vector<double> nr, np, nd;
	for (std::size_t i = 0; i < rows.size(); ++i)
	{
		const Row& r = rows[i];
		step(m, r, i ? &rows[i - 1] : nullptr, e);
		const double dpsi = wrap(r.true_yaw - r.yaw);
		const Eigen::Vector3d v(r.v_x, r.v_y, 0), v_true(r.true_v_x, r.true_v_y, 0);
		Eigen::Vector3d pred, real;
		if (frame == VelocityErrorFrame::body)
		{
			pred = e + frameTerm(m, dpsi, v);
			real = v_true - v;
		}
		else
		{
			// e is C_B0(ψ̂)ᵀ e_V; C_B0(ψ)ᵀ e_V = R(−Δψ) e, which is e to first order.
			pred = m.exact_rotation ? Eigen::Vector3d(rotZ(-dpsi) * e) : e;
			real = v_true - rotZ(-dpsi) * v;  // C_B0(ψ)ᵀ (C_B0(ψ) v_B − C_B0(ψ̂) v̂_B)
		}
		const double rx = real.x(), ry = real.y();
		s.t.push_back(r.t);
		s.pred_x.push_back(pred.x());
		s.pred_y.push_back(pred.y());
		s.real_x.push_back(rx);
		s.real_y.push_back(ry);
		nr.push_back(std::hypot(rx, ry));
		np.push_back(std::hypot(pred.x(), pred.y()));
		nd.push_back(std::hypot(rx - pred.x(), ry - pred.y()));
	}
	s.real = ErrorStats::of(nr);
	s.predicted = ErrorStats::of(np);
	s.difference = ErrorStats::of(nd);
	s.correlation_x = correlation(s.pred_x, s.real_x);
	s.correlation_y = correlation(s.pred_y, s.real_y);
	return s;
}

void VelocityErrorSeries::writeCsv(const std::string& path) const
{
	io::AtomicFile f(path);
	f.stream() << "t,pred_x,pred_y,real_x,real_y\n";
	char b[160];
	for (std::size_t i = 0; i < t.size(); ++i)
	{
		std::snprintf(b, sizeof(b), "%.4f,%.5f,%.5f,%.5f,%.5f\n", t[i], pred_x[i], pred_y[i],
		              real_x[i], real_y[i]);
		f.stream() << b;
	}
	f.commit();
}
}  // namespace skidloc::eval
