#include <skidloc/eval/eval_plots.h>
#include <skidloc/io/gnuplot.h>

#include <filesystem>
#include <sstream>

namespace skidloc::eval
{
namespace
{
using io::gnuplotQuote;

std::string header(const std::string& png, const std::string& title)
{
	return "set terminal pngcairo size 1000,700 noenhanced\nset output " + gnuplotQuote(png) +
	       "\nset title " + gnuplotQuote(title) + "\nset grid\nset key outside right\n";
}

/** One curve of a CSV column (or expression `y`) against t − t0. */
std::string overTime(const std::string& csv, const std::string& t0, const std::string& y,
                     const std::string& style, const std::string& title)
{
	return gnuplotQuote(csv) + " using (column('t')-" + t0 + "):" + y + " with " + style +
	       " title '" + title + "'";
}

const char* const kCsv = "set datafile separator ','\n";

/** xy.png: the ground truth and every estimate. */
std::string plotXy(const PlotInputs& in, const std::string& dir)
{
	const std::string png = dir + "/xy.png";
	std::ostringstream s;
	s << header(png, "XY trajectories (ground truth and estimates)")
	  << "set size ratio -1\nset xlabel 'x [m]'\nset ylabel 'y [m]'\n"
	  << "plot " << gnuplotQuote(in.gt_tum)
	  << " using 2:3 with lines lw 3 lc rgb '#000000' title 'ground truth'";
	for (std::size_t i = 0; i < in.est_tums.size(); ++i)
		s << ", " << gnuplotQuote(in.est_tums[i]) << " using 2:3 with lines lw 1.5 title "
		  << gnuplotQuote(in.names[i]);
	s << "\n";
	io::runGnuplot(s.str());
	return png;
}

/** slips.png: the first estimate's wheel slips and the true ones. */
std::string plotSlips(const PlotInputs& in, const std::string& dir, const std::string& t0)
{
	const std::string png = dir + "/slips.png";
	std::ostringstream s;
	s << header(png, "Wheel slips: estimated (" + in.names.front() + ") and true") << kCsv
	  << "set xlabel 't [s]'\nset ylabel 'slip'\nset yrange [-0.3:0.3]\n"
	  << "plot "
	  << overTime(in.truth_csv, t0, "'slip_l'", "lines lw 2 lc rgb '#c00000'", "true left") << ", "
	  << overTime(in.truth_csv, t0, "'slip_r'", "lines lw 2 lc rgb '#0050c0'", "true right") << ", "
	  << overTime(in.states_csv, t0, "'slip_l'", "lines lc rgb '#ff8080'", "estimated left") << ", "
	  << overTime(in.states_csv, t0, "'slip_r'", "lines lc rgb '#80a0ff'", "estimated right")
	  << "\n";
	io::runGnuplot(s.str());
	return png;
}

/** s.png: measured S, Ŝ(γ) and the true S, true sliding and the alerts. */
std::string plotS(const PlotInputs& in, const std::string& dir, const std::string& t0)
{
	const std::string png = dir + "/s.png";
	std::ostringstream s;
	s << header(png, in.alerts.empty()
	                     ? "S = -v_Gy / yaw rate: estimated and true; shaded: true sliding"
	                     : "S = -v_Gy / yaw rate; shaded: true sliding; red band: alerts")
	  << kCsv;
	int n = 1;
	for (const auto& [a, b] : in.alerts)
		s << "set object " << n++ << " rect from " << a - in.t0 << ",-20 to " << b - in.t0
		  << ",-14 fc rgb '#d00000' fs solid 0.7 noborder\n";
	s << "set xlabel 't [s]'\nset ylabel 'S [cm]'\nset yrange [-20:60]\nset style fill "
	     "transparent solid 0.25 noborder\n"
	  << "plot "
	  << overTime(in.truth_csv, t0, "(column('sliding') > 0 ? 60 : -20)",
	              "filledcurves y1=-20 lc rgb '#ffa000'", "true sliding")
	  << ", "
	  << overTime(in.truth_csv, t0, "(column('S')*100)", "lines lw 2 lc rgb '#000000'", "true S")
	  << ", "
	  << overTime(in.states_csv, t0, "(column('s_measured')*100)", "lines lc rgb '#c00000'",
	              "estimated S")
	  << ", "
	  << overTime(in.states_csv, t0, "(column('s_hat')*100)", "lines dt 2 lc rgb '#0050c0'",
	              "S_hat(gamma)")
	  << "\n";
	io::runGnuplot(s.str());
	return png;
}

/** velocity_error.png: the real velocity error and the one (23)-(24) predict. */
std::string plotVelocityError(const PlotInputs& in, const std::string& dir, const std::string& t0)
{
	const std::string png = dir + "/velocity_error.png";
	const std::string& v = in.velocity_error_csv;
	std::ostringstream s;
	s << header(png,
	            "Body-frame velocity error: real and predicted from the yaw error by (23)-(24)")
	  << kCsv << "set xlabel 't [s]'\nset ylabel 'velocity error [m/s]'\n"
	  << "plot " << overTime(v, t0, "'real_x'", "lines lw 2 lc rgb '#c00000'", "real, x") << ", "
	  << overTime(v, t0, "'pred_x'", "lines lc rgb '#ff9090'", "predicted, x") << ", "
	  << overTime(v, t0, "'real_y'", "lines lw 2 lc rgb '#0050c0'", "real, y") << ", "
	  << overTime(v, t0, "'pred_y'", "lines lc rgb '#90b0ff'", "predicted, y") << "\n";
	io::runGnuplot(s.str());
	return png;
}

}  // namespace

std::vector<std::string> writeEvalPlots(const PlotInputs& in, const std::string& dir)
{
	std::filesystem::create_directories(dir);
	const std::string t0 = std::to_string(in.t0);
	std::vector<std::string> written{plotXy(in, dir)};
	if (in.states_csv.empty() || in.truth_csv.empty()) return written;
	written.push_back(plotSlips(in, dir, t0));
	written.push_back(plotS(in, dir, t0));
	if (!in.velocity_error_csv.empty()) written.push_back(plotVelocityError(in, dir, t0));
	return written;
}
}  // namespace skidloc::eval
