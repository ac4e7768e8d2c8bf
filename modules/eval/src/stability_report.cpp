#include <skidloc/eval/stability_report.h>
#include <skidloc/io/atomic_file.h>
#include <skidloc/io/gnuplot.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace skidloc::eval
{
void writeStabilityCsv(const std::vector<dynamics::StabilityComparison>& cs,
                       const std::string& path)
{
	io::AtomicFile f(path);
	f.stream() << "terrain,outer_speed,radius,omega_l,omega_r,v_x,v_y,yaw_rate,S,sliding_share,"
	              "s_drift,vy_drift,yaw_ratio,past_peak,diverging,turn_lost,stable,stable_paper,"
	              "stable_derived\n";
	char b[400];
	for (const auto& c : cs)
		for (std::size_t i = 0; i < c.runs.size(); ++i)
		{
			const auto& r = c.runs[i];
			std::snprintf(b, sizeof(b),
			              "%s,%.3f,%.3f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.4f,%.3g,%.3g,%.4f,%d,%d,%d,"
			              "%d,%d,%d\n",
			              c.terrain.c_str(), r.outer_speed, r.radius, r.omega_l, r.omega_r, r.v_x,
			              r.v_y, r.yaw_rate, r.S, r.sliding_share, r.s_drift, r.vy_drift,
			              r.yaw_ratio, r.past_peak, r.diverging, r.turn_lost, r.stable(),
			              r.radius >= c.paper, static_cast<bool>(c.derived_stable[i]));
			f.stream() << b;
		}
	f.commit();
}

namespace
{
constexpr double kPivotX = 0.05;  // where pivot turns (radius 0) go on the log axis [m]

/** Data blocks of one panel: runs (index 2k) and boundaries (index 2k + 1). */
void writePanelData(std::ostream& d, const dynamics::StabilityComparison& c, double x_max)
{
	for (const auto& r : c.runs)
		d << std::max(r.radius, kPivotX) << ' ' << r.outer_speed << ' ' << r.stable() << '\n';
	d << "\n\n";
	const auto clip = [&](double x) { return std::isfinite(x) ? std::max(x, kPivotX) : x_max; };
	for (std::size_t i = 0; i < c.outer_speeds.size(); ++i)
		d << clip(c.empirical[i]) << ' ' << clip(c.derived[i]) << ' ' << c.outer_speeds[i] << '\n';
	d << "\n\n";
}

std::string panelScript(const dynamics::StabilityComparison& c, const std::string& data,
                        std::size_t k)
{
	const std::string q = io::gnuplotQuote(data);
	char t[200];
	std::snprintf(t, sizeof(t), "%s: (31) agrees on %.0f %%, derived on %.0f %% of the runs",
	              c.terrain.c_str(), 100 * c.agreement_paper, 100 * c.agreement_derived);
	std::ostringstream s;
	s << "set title " << io::gnuplotQuote(t) << "\n"
	  << "set arrow 1 from " << c.paper << ", graph 0 to " << c.paper
	  << ", graph 1 nohead lw 2 dt 3 lc rgb '#e08000'\n"
	  << "plot " << q << " index " << 2 * k
	  << " using 1:($3 == 1 ? $2 : 1/0) with points pt 7 ps 0.8 lc rgb '#20a020' title 'stable', "
	  << q << " index " << 2 * k
	  << " using 1:($3 == 0 ? $2 : 1/0) with points pt 2 ps 0.8 lc rgb '#d02020' "
	     "title 'unstable', "
	  << q << " index " << 2 * k + 1
	  << " using 1:3 with linespoints lw 2 pt 6 lc rgb '#000000' title 'simulator boundary', " << q
	  << " index " << 2 * k + 1
	  << " using 2:3 with lines lw 2 dt 2 lc rgb '#0050c0' title 'derived condition', "
	  << "NaN with lines lw 2 dt 3 lc rgb '#e08000' title 'R_min of (31)'\n";
	return s.str();
}
}  // namespace

void writeStabilityMap(const std::vector<dynamics::StabilityComparison>& cs,
                       const std::string& title, const std::string& png)
{
	const auto data = std::filesystem::path(png).replace_extension(".map.tmp").string();
	double x_max = 1.0, v_max = 0.1;
	for (const auto& c : cs)
		for (const auto& r : c.runs)
			x_max = std::max(x_max, r.radius), v_max = std::max(v_max, r.outer_speed);
	{
		std::ofstream d(data);
		for (const auto& c : cs) writePanelData(d, c, x_max);
	}
	const int cols = cs.size() > 1 ? 2 : 1, rows = static_cast<int>((cs.size() + cols - 1) / cols);
	std::ostringstream s;
	s << "set terminal pngcairo size " << 700 * cols << "," << 520 * rows << " noenhanced\n"
	  << "set output " << io::gnuplotQuote(png) << "\n"
	  << "set multiplot layout " << rows << "," << cols << " title " << io::gnuplotQuote(title)
	  << "\nset logscale x\nset xrange [" << 0.8 * kPivotX << ":" << 1.25 * x_max << "]\n"
	  << "set xlabel 'no-slip turning radius [m] (pivot turns at " << kPivotX << ")'\n"
	  << "set ylabel 'outer wheels rim speed [m/s]'\nset yrange [0:" << 1.6 * v_max
	  << "]\nset grid\nset key top left opaque box\n";
	for (std::size_t k = 0; k < cs.size(); ++k) s << panelScript(cs[k], data, k);
	s << "unset multiplot\n";
	io::runGnuplot(s.str(), data);
}
}  // namespace skidloc::eval
