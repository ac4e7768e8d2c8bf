#include <skidloc/io/csv_table.h>
#include <skidloc/io/errors.h>
#include <skidloc/io/gnuplot.h>
#include <skidloc/sim/s_model_calibration.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace skidloc::sim
{
namespace
{
/** Truth rows as `fit` needs them: time increasing, gamma finite, sliding 0 or 1 (S may be
 *  NaN: no S at standstill). Throws InputError naming the file and line. */
void checkTruthRow(const std::string& file, std::size_t row, double t, double t_before,
                   double gamma, double sliding)
{
	const auto fail = [&](const std::string& what)
	{ throw io::InputError(file + ": line " + std::to_string(row + 2) + ": " + what); };
	if (!std::isfinite(t)) fail("t is not a finite number");
	if (row > 0 && !(t > t_before)) fail("t does not increase (" + std::to_string(t) + ")");
	if (!std::isfinite(gamma)) fail("gamma is not a finite number");
	if (sliding != 0 && sliding != 1) fail("sliding must be 0 or 1");
}
}  // namespace

SCalibration calibrateSModel(const std::vector<std::string>& files, double a1)
{
	SCalibration c;
	for (const auto& f : files)
	{
		const auto t = io::CsvTable::read(f);
		const auto time = t.numbers("t"), gamma = t.numbers("gamma"), S = t.numbers("S"),
		           sliding = t.numbers("sliding");
		for (std::size_t i = 0; i < gamma.size(); ++i)
		{
			checkTruthRow(f, i, time[i], i ? time[i - 1] : 0.0, gamma[i], sliding[i]);
			if (sliding[i] != 0)
				++c.excluded_sliding;
			else if (!std::isfinite(S[i]))
				++c.excluded_no_s;
			else
				c.samples.push_back({gamma[i], S[i]});
		}
	}
	c.fit = kinematics::fitSModel(c.samples, a1);
	// The ranges config/robot.yaml accepts: a fit outside them (degenerate data, e.g. one
	// value of gamma) is no model.
	const auto& m = c.fit.model;
	if (!(m.a2 >= 0 && m.a2 <= 1e3 && m.a3 >= 1e-4 && m.a3 <= 1e3) ||
	    !std::isfinite(c.fit.rms_residual))
		throw std::runtime_error(
		    "fit: no usable S model from " + std::to_string(c.samples.size()) +
		    " samples (a2 = " + std::to_string(m.a2) + ", a3 = " + std::to_string(m.a3) +
		    "; robot.yaml needs a2 in [0, 1000], a3 in [0.0001, 1000]): the data do not "
		    "determine it (too few distinct gamma values?)");
	return c;
}

void plotSCalibration(const SCalibration& c, const std::string& png)
{
	const auto data = std::filesystem::path(png).replace_extension(".samples.tmp");
	{
		std::ofstream d(data);
		for (std::size_t i = 0; i < c.samples.size(); i += 5)  // thin out for the plot
			d << c.samples[i].gamma << ' ' << c.samples[i].S * 100 << '\n';
	}
	const auto& m = c.fit.model;
	const kinematics::SModel paper;
	char fn[512];
	std::snprintf(
	    fn, sizeof(fn),
	    "fit(x) = 100*%.6g/(%.6g*abs(x) + %.6g)\npaper(x) = 100*%.6g/(%.6g*abs(x) + %.6g)\n", m.a1,
	    m.a2, m.a3, paper.a1, paper.a2, paper.a3);
	std::string script =
	    "set terminal pngcairo size 900,600 noenhanced\nset output " + io::gnuplotQuote(png) +
	    "\n" + fn +
	    "set xlabel 'gamma (eq. 9)'\nset ylabel 'S [cm]'\nset grid\n"
	    "set title 'S(gamma): simulator truth and the fitted eq. (10), RMS residual " +
	    std::to_string(c.fit.rms_residual * 100).substr(0, 5) +
	    " cm'\n"
	    "set yrange [0:30]\nset xrange [-1:1]\nset samples 400\n"
	    "plot " +
	    io::gnuplotQuote(data.string()) +
	    " using 1:2 with points pt 7 ps 0.3 lc rgb '#808080' title 'truth (not sliding)', "
	    "fit(x) with lines lw 2 lc rgb '#c00000' title 'fitted (10)', "
	    "paper(x) with lines lw 2 dt 2 lc rgb '#0060c0' title 'paper (10): 2.148 cm, 0.249, "
	    "0.039'\n";
	io::runGnuplot(script, data.string());
}

}  // namespace skidloc::sim
