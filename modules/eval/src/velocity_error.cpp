#include <skidloc/eval/velocity_error.h>
#include <skidloc/io/atomic_file.h>
#include <skidloc/io/csv_table.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace skidloc::eval
{
VelocityErrorSeries predictVelocityErrors(const std::string& states_csv,
                                          const std::string& truth_csv)
{
	return predictVelocityErrors(io::CsvTable::read(states_csv), io::CsvTable::read(truth_csv));
}

VelocityErrorSeries predictVelocityErrors(const io::CsvTable& est, const io::CsvTable& tru)
{
	const auto te = est.numbers("t"), yaw = est.numbers("yaw"), vx = est.numbers("v_x"),
	           vy = est.numbers("v_y");
	const auto ax = est.numbers("a_x"), ay = est.numbers("a_y"), dt = est.numbers("dt");
	std::vector<std::vector<double>> g(9);
	for (int k = 0; k < 9; ++k)
		g[k] = est.numbers("g_" + std::to_string(k / 3) + std::to_string(k % 3));
	const auto tt = tru.numbers("t"), tyaw = tru.numbers("yaw"), tvx = tru.numbers("v_x"),
	           tvy = tru.numbers("v_y");

	VelocityErrorSeries s;
	Eigen::Vector3d e = Eigen::Vector3d::Zero();  // e_v(k−1|k−1); the run starts at rest, known
	std::vector<double> nr, np, nd;
	for (std::size_t i = 0; i < te.size(); ++i)
	{
		const auto it = std::lower_bound(tt.begin(), tt.end(), te[i] - 1e-3);
		if (it == tt.end() || std::abs(*it - te[i]) > 1e-3) continue;
		const std::size_t k = it - tt.begin();
		const double dpsi = std::remainder(tyaw[k] - yaw[i], 2 * M_PI);  // Δψ(k)
		Eigen::Matrix3d G;
		for (int r = 0; r < 9; ++r) G(r / 3, r % 3) = std::isfinite(g[r][i]) ? g[r][i] : 0.0;
		// (23): e_v(k|k−1) = e_v(k−1|k−1) − ΔT C_B0ᵀ F_V e_Θ; with only a yaw error,
		// C_B0ᵀ (∂C/∂ψ) A_B Δψ = (−a_By, a_Bx, 0) Δψ on level ground.
		if (std::isfinite(dt[i])) e -= dt[i] * Eigen::Vector3d(-ay[i], ax[i], 0) * dpsi;
		// (24): e_v(k|k) = [I − G] e_v(k|k−1) − G [v_By, −v_Bx, 0]ᵀ Δψ
		e = (Eigen::Matrix3d::Identity() - G) * e - G * Eigen::Vector3d(vy[i], -vx[i], 0) * dpsi;
		const double rx = tvx[k] - vx[i], ry = tvy[k] - vy[i];
		s.t.push_back(te[i]);
		s.pred_x.push_back(e.x());
		s.pred_y.push_back(e.y());
		s.real_x.push_back(rx);
		s.real_y.push_back(ry);
		nr.push_back(std::hypot(rx, ry));
		np.push_back(std::hypot(e.x(), e.y()));
		nd.push_back(std::hypot(rx - e.x(), ry - e.y()));
	}
	s.real = ErrorStats::of(nr);
	s.predicted = ErrorStats::of(np);
	s.difference = ErrorStats::of(nd);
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
