// `skidloc fit`: truth CSVs → fitted Ŝ(γ) coefficients (and a plot).

#include "fit_command.h"

#include "signals.h"

#include <skidloc/sim/s_model_calibration.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

namespace skidloc::app
{
namespace
{
struct FitArgs
{
	std::vector<std::string> truth;
	double a1 = 0.02148;
	std::string plot;
	bool json = false;
};

int runFit(const FitArgs& a)
{
	const auto c = sim::calibrateSModel(a.truth, a.a1);
	if (!a.plot.empty()) sim::plotSCalibration(c, a.plot);
	const auto& m = c.fit.model;
	if (a.json)
	{
		nlohmann::ordered_json j;
		j["a1"] = m.a1;
		j["a2"] = m.a2;
		j["a3"] = m.a3;
		j["rms_residual"] = c.fit.rms_residual;
		j["samples"] = c.fit.samples_used;
		j["excluded_sliding"] = c.excluded_sliding;
		j["excluded_without_S"] = c.excluded_no_s;
		std::cout << j.dump(2) << "\n";
		return 0;
	}
	std::printf("s_model:                 # eq. (10), fitted to %zu samples\n", c.fit.samples_used);
	std::printf("  a1: %.6f            # [m] (normalisation, fixed)\n", m.a1);
	std::printf("  a2: %.6f\n  a3: %.6f\n", m.a2, m.a3);
	std::printf("# RMS residual %.4f m; excluded %zu sliding samples, %zu without S\n",
	            c.fit.rms_residual, c.excluded_sliding, c.excluded_no_s);
	return 0;
}
}  // namespace

void addFitCommand(CLI::App& app)
{
	auto a = std::make_shared<FitArgs>();
	auto* cmd = app.add_subcommand(
	    "fit",
	    "Fit the coefficients a1..a3 of eq. (10), S_hat(gamma) = a1/(a2|gamma| + a3), to the "
	    "(gamma, S) columns of truth CSV files (X.truth.csv from `skidloc sim`), leaving out "
	    "sliding samples. (10) only fixes a2/a1 and a3/a1, so a1 is held at --a1. Prints an "
	    "s_model block for config/robot.yaml.");
	cmd->add_option("--truth", a->truth, "Truth CSV file(s) with gamma, S and sliding columns")
	    ->required();
	cmd->add_option("--a1", a->a1, "Normalisation a1 [m]")->capture_default_str();
	cmd->add_option("--plot", a->plot, "Write a PNG of samples and curves here");
	cmd->add_flag("--json", a->json, "Print one JSON object");
	cmd->callback([a]() { throw ExitCode{runFit(*a)}; });
}

}  // namespace skidloc::app
