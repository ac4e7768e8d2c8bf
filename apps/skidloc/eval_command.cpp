// `skidloc eval`: estimates + ground truth → metrics (text, JSON or a Markdown row) and plots.

#include "eval_command.h"

#include "eval_runs.h"
#include "signals.h"

#include <skidloc/eval/eval_plots.h>
#include <skidloc/eval/slide_scoring.h>
#include <skidloc/eval/state_metrics.h>
#include <skidloc/eval/trajectory_metrics.h>
#include <skidloc/eval/velocity_error.h>
#include <skidloc/io/csv_table.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace skidloc::app
{
namespace
{
namespace fs = std::filesystem;
using nlohmann::ordered_json;

struct EvalArgs
{
	std::string gt, truth, plot, align = "none", names, slides, alerts, velocity_model = "derived",
	                             velocity_frame = "inertial";
	std::vector<std::string> est, runs;
	double rpe_distance = 1.0;
	bool json = false, markdown = false, planar = false;
};

ordered_json stats(const eval::ErrorStats& s)
{
	return {{"rmse", s.rmse}, {"mean", s.mean}, {"median", s.median}, {"max", s.max}, {"n", s.n}};
}

ordered_json slideScoreJson(const eval::SlideScore& sc)
{
	return {{"true_slides", sc.true_slides},
	        {"alerts", sc.alerts},
	        {"detected", sc.detected},
	        {"precision", sc.precision},
	        {"recall", sc.recall},
	        {"latency_median",
	         sc.latencies.empty() ? ordered_json(nullptr) : ordered_json(sc.latency.median)},
	        {"latency_max", sc.latencies.empty() ? ordered_json(nullptr)
	                                             : ordered_json(*std::max_element(
	                                                   sc.latencies.begin(), sc.latencies.end()))},
	        {"latencies", sc.latencies},
	        {"false_alarms_per_minute", sc.false_alarms_per_minute},
	        {"stability_warnings", sc.warnings},
	        {"stability_warnings_at_slides", sc.warnings_before_or_during_slides}};
}

std::string statesBeside(const std::string& tum)
{
	const auto p = fs::path(tum).parent_path() / "states.csv";
	return fs::exists(p) ? p.string() : std::string();
}

/** The --names of the estimates, or the folder each --est is in. */
std::vector<std::string> estimateNames(const EvalArgs& a)
{
	std::vector<std::string> names;
	std::stringstream ns(a.names);
	for (std::string n; std::getline(ns, n, ',');) names.push_back(n);
	if (!names.empty() && names.size() != a.est.size())
		throw std::runtime_error("--names gives " + std::to_string(names.size()) + " names for " +
		                         std::to_string(a.est.size()) + " --est files");
	for (std::size_t i = names.size(); i < a.est.size(); ++i)
		names.push_back(fs::path(a.est[i]).parent_path().filename().string());
	return names;
}

/** `parse()`, its std::invalid_argument one error naming the option. */
template <class Parse>
auto parseOption(const char* name, const Parse& parse)
{
	try
	{
		return parse();
	}
	catch (const std::invalid_argument& e)
	{
		throw std::runtime_error(std::string(name) + ": " + e.what());
	}
}

/** With --truth: the slip and S errors of the states.csv beside estimate i, and the
 *  velocity-error prediction of (20)–(24) when it logs its gains. */
void addTruthErrors(const EvalArgs& a, std::size_t i, const io::CsvTable& truth, ordered_json& e)
{
	const std::string states = statesBeside(a.est[i]);
	if (states.empty()) return;
	const auto vmodel = parseOption(
	    "--velocity-model", [&] { return eval::VelocityErrorModel::parse(a.velocity_model); });
	const auto vframe = parseOption(
	    "--velocity-frame", [&] { return eval::parseVelocityErrorFrame(a.velocity_frame); });
	const auto table = io::CsvTable::read(states);
	const auto s = eval::compareStates(table, truth);
	e["slip_rmse"] = {{"left", s.slip_left.rmse}, {"right", s.slip_right.rmse}};
	e["s_rmse"] = s.s.n ? ordered_json(s.s.rmse) : ordered_json(nullptr);
	if (!table.has("dt")) return;  // only a filter that logs its gains
	const auto v = eval::predictVelocityErrors(table, truth, vmodel, vframe);
	e["velocity_error"] = {{"model", a.velocity_model},
	                       {"frame", a.velocity_frame},
	                       {"real_rmse", v.real.rmse},
	                       {"predicted_rmse", v.predicted.rmse},
	                       {"difference_rmse", v.difference.rmse},
	                       {"correlation_x", v.correlation_x},
	                       {"correlation_y", v.correlation_y}};
	if (i == 0 && !a.plot.empty())
	{
		std::filesystem::create_directories(a.plot);
		v.writeCsv(a.plot + "/velocity_error.csv");
	}
}

/** One estimate's entry of `estimates`. */
ordered_json estimateJson(const EvalArgs& a, std::size_t i, const std::string& name,
                          const std::vector<io::StampedPose>& gt,
                          const std::optional<io::CsvTable>& truth)
{
	const auto m = eval::compareTrajectories(
	    gt, io::readTum(a.est[i]), eval::parseAlignment(a.align), a.rpe_distance, a.planar);
	ordered_json e;
	e["name"] = name;
	e["est"] = a.est[i];
	e["ate"] = stats(m.ate);
	e["rpe"] = stats(m.rpe);
	e["rpe_distance"] = m.rpe_distance;
	e["path_length"] = m.path_length;
	e["final_error"] = m.final_error;
	e["final_drift_percent"] = m.final_drift_percent;
	if (truth) addTruthErrors(a, i, *truth, e);
	return e;
}

/** With --slides and --alerts: `slides` (every alert) and `slides_by_kind`. */
void addSlideScores(const EvalArgs& a, const std::vector<io::StampedPose>& gt, ordered_json& out)
{
	if (!a.slides.empty() != !a.alerts.empty())
		throw std::runtime_error("give both --slides and --alerts, or neither");
	if (a.slides.empty()) return;
	const auto slides = eval::readSlides(a.slides), skipped = eval::readSkipped(a.slides);
	const auto alerts = eval::readAlerts(a.alerts);
	const double duration = gt.back().t - gt.front().t;
	out["slides"] = slideScoreJson(eval::scoreSlides(slides, alerts, duration, skipped));
	out["slides_by_kind"] = ordered_json::object();
	for (const auto& k : eval::alertKinds())
		out["slides_by_kind"][k] =
		    slideScoreJson(eval::scoreSlidesOfKind(slides, alerts, k, duration, skipped));
}

void printMarkdown(const ordered_json& out)
{
	for (const auto& e : out["estimates"])
	{
		std::printf("| %s | %.3f | %.3f | %.3f | %.2f |", e["name"].get<std::string>().c_str(),
		            e["ate"]["rmse"].get<double>(), e["ate"]["max"].get<double>(),
		            e["rpe"]["rmse"].get<double>(), e["final_drift_percent"].get<double>());
		if (e.contains("slip_rmse"))
			std::printf(" %.3f / %.3f | %s |\n", e["slip_rmse"]["left"].get<double>(),
			            e["slip_rmse"]["right"].get<double>(),
			            e["s_rmse"].is_null()
			                ? "–"
			                : (std::to_string(e["s_rmse"].get<double>() * 100).substr(0, 4) + " cm")
			                      .c_str());
		else
			std::printf(" – | – |\n");
	}
}

void printText(const ordered_json& out, double rpe_distance)
{
	if (out.contains("slides"))
	{
		const auto& sl = out["slides"];
		std::printf("slides: %zu true, %zu alerts, precision %.2f, recall %.2f",
		            sl["true_slides"].get<std::size_t>(), sl["alerts"].get<std::size_t>(),
		            sl["precision"].get<double>(), sl["recall"].get<double>());
		if (!sl["latency_median"].is_null())
			std::printf(", latency median %.2f s (max %.2f s)", sl["latency_median"].get<double>(),
			            sl["latency_max"].get<double>());
		std::printf(", %.2f false alarms/min, %zu stability warnings\n",
		            sl["false_alarms_per_minute"].get<double>(),
		            sl["stability_warnings"].get<std::size_t>());
	}
	for (const auto& e : out["estimates"])
	{
		std::printf(
		    "%s: ATE RMSE %.3f m (mean %.3f, max %.3f), RPE(%.1f m) RMSE %.3f m, final drift "
		    "%.2f %% of %.1f m",
		    e["name"].get<std::string>().c_str(), e["ate"]["rmse"].get<double>(),
		    e["ate"]["mean"].get<double>(), e["ate"]["max"].get<double>(), rpe_distance,
		    e["rpe"]["rmse"].get<double>(), e["final_drift_percent"].get<double>(),
		    e["path_length"].get<double>());
		if (e.contains("slip_rmse"))
			std::printf(", slip RMSE %.3f/%.3f", e["slip_rmse"]["left"].get<double>(),
			            e["slip_rmse"]["right"].get<double>());
		if (e.contains("s_rmse") && !e["s_rmse"].is_null())
			std::printf(", S RMSE %.3f m", e["s_rmse"].get<double>());
		if (e.contains("velocity_error"))
			std::printf(
			    ", velocity error RMSE real %.3f / predicted from yaw %.3f m/s "
			    "(correlation %.2f / %.2f in x / y)",
			    e["velocity_error"]["real_rmse"].get<double>(),
			    e["velocity_error"]["predicted_rmse"].get<double>(),
			    e["velocity_error"]["correlation_x"].get<double>(),
			    e["velocity_error"]["correlation_y"].get<double>());
		std::printf("\n");
	}
}

int runEval(const EvalArgs& a)
{
	const auto gt = io::readTum(a.gt);
	if (gt.empty()) throw std::runtime_error(a.gt + ": no poses");
	const auto names = estimateNames(a);
	ordered_json out;
	out["gt"] = a.gt;
	out["alignment"] = a.align;
	out["estimates"] = ordered_json::array();
	std::optional<io::CsvTable> truth;  // read once, compared with every estimate
	if (!a.truth.empty()) truth = io::CsvTable::read(a.truth);
	// Both checked before any estimate is read (an error names the option).
	parseOption("--velocity-model",
	            [&] { return eval::VelocityErrorModel::parse(a.velocity_model); });
	parseOption("--velocity-frame",
	            [&] { return eval::parseVelocityErrorFrame(a.velocity_frame); });
	for (std::size_t i = 0; i < a.est.size(); ++i)
		out["estimates"].push_back(estimateJson(a, i, names[i], gt, truth));
	addSlideScores(a, gt, out);
	if (!a.plot.empty())
	{
		eval::PlotInputs p{
		    a.gt,    a.est,        names, a.est.empty() ? "" : statesBeside(a.est.front()),
		    a.truth, gt.front().t, "",    {}};
		if (fs::exists(a.plot + "/velocity_error.csv"))
			p.velocity_error_csv = a.plot + "/velocity_error.csv";
		if (!a.alerts.empty())
			for (const auto& e : eval::readAlerts(a.alerts)) p.alerts.emplace_back(e.start, e.end);
		out["plots"] = eval::writeEvalPlots(p, a.plot);
	}
	if (a.json)
		std::cout << out.dump(2) << "\n";
	else if (a.markdown)
		printMarkdown(out);
	else
		printText(out, a.rpe_distance);
	return 0;
}
/** The options of one comparison (--gt, --est) that --runs does not take. */
std::vector<CLI::Option*> addComparisonOptions(CLI::App* cmd, EvalArgs& a)
{
	auto* truth = cmd->add_option("--truth", a.truth,
	                              "Simulator truth CSV (X.truth.csv) for slip and S errors");
	auto* align =
	    cmd->add_option(
	           "--align", a.align,
	           "Alignment before ATE: none (default: runs start at a known pose), se2, se3")
	        ->check(CLI::IsMember({"none", "se2", "se3"}));
	auto* planar = cmd->add_flag("--planar", a.planar,
	                             "ATE and RPE in x and y only (a reference whose height says "
	                             "nothing: GNSS altitude, ICP on rolling ground)");
	auto* rpe =
	    cmd->add_option("--rpe-distance", a.rpe_distance, "Travelled distance of the RPE pairs [m]")
	        ->capture_default_str()
	        ->check(CLI::PositiveNumber);
	auto* plot = cmd->add_option(
	    "--plot", a.plot,
	    "Write PNG plots into this folder (xy.png; with --truth also slips.png, s.png and "
	    "velocity_error.png, the real velocity error beside the one (23)-(24) predict from the "
	    "yaw error)");
	auto* vmodel =
	    cmd->add_option(
	           "--velocity-model", a.velocity_model,
	           "Form of the velocity-error prediction (23)-(24) with --truth: derived (the "
	           "default: sign of the yaw term derived, exact rotations, ...), printed (as "
	           "the paper prints it), or printed+LIST with LIST a comma-separated subset of "
	           "sign,exact,rotation,sequential,pre_update (docs/equations.md)")
	        ->capture_default_str();
	auto* vframe =
	    cmd->add_option("--velocity-frame", a.velocity_frame,
	                    "Which velocity error --truth compares: inertial (the paper's e_v, the "
	                    "inertial velocity error in body axes) or body (true minus estimated body "
	                    "velocity, what the pseudo-measurements see)")
	        ->capture_default_str();
	auto* slides = cmd->add_option("--slides", a.slides,
	                               "True sliding intervals (X.slides.json), to score --alerts");
	auto* alerts = cmd->add_option(
	    "--alerts", a.alerts,
	    "Slide alerts (DIR/alerts.jsonl): precision, recall, latency, false alarms");
	return {truth, slides, alerts, plot, align, rpe, planar, vmodel, vframe};
}

}  // namespace

void addEvalCommand(CLI::App& app)
{
	auto a = std::make_shared<EvalArgs>();
	auto* cmd = app.add_subcommand(
	    "eval",
	    "Compare estimated trajectories (TUM, e.g. OUT/trajectory.tum) with ground truth: ATE "
	    "(RMSE, mean, median, max), RPE over a travelled distance, final drift in % of the path; "
	    "with --truth also slip and S RMSE from the states.csv beside each estimate. With --runs "
	    "instead: statistics over many replay runs (median, 90th percentile, mean of each run's "
	    "errors), the pooled slide scores and the consistency of the covariances (NEES).");
	auto* gt = cmd->add_option("--gt", a->gt, "Ground truth TUM file (X.gt.tum)");
	auto* est = cmd->add_option("--est", a->est, "Estimated TUM file(s)");
	auto* runs = cmd->add_option(
	    "--runs", a->runs,
	    "Replay output folders (instead of --gt/--est): each folder's ground truth is found "
	    "beside the rawlog its summary.json names (X.gt.tum required; X.truth.csv and "
	    "X.slides.json used when present). Per run: ATE RMSE, final drift, final and max |yaw "
	    "error|, the NEES of (x, y, yaw) (time average, share of samples inside the 95 % "
	    "chi2(3) band, per component; needs X.truth.csv and states.csv's covariance columns), "
	    "slide scores. Summary: n, median, 90th percentile (linear interpolation between order "
	    "statistics) and mean of each; slide precision and recall pooled over the runs; when "
	    "all runs are of one scenario with the same sample times, Bar-Shalom's N-run NEES test "
	    "(mean over time of the runs' mean NEES against [chi2_3N(0.025)/N, chi2_3N(0.975)/N]). "
	    "--markdown prints one row: name (--names), n, ATE median, ATE p90, drift median, final "
	    "yaw median, max yaw p90, NEES median, N-run NEES [band], precision, recall");
	for (auto* other : {gt, est}) runs->excludes(other);
	cmd->add_option("--names", a->names,
	                "Comma-separated names of the estimates (default: their folders); with "
	                "--runs the name of the Markdown row");
	for (auto* other : addComparisonOptions(cmd, *a))
		runs->excludes(other);  // --runs compares without alignment, RPE over 1 m
	cmd->add_flag("--json", a->json,
	              "Print one JSON object (with --runs: {\"runs\": [...], \"summary\": {...}})");
	cmd->add_flag("--markdown", a->markdown,
	              "Print one Markdown table row per estimate (with --runs: one for the summary)");
	cmd->callback(
	    [a]()
	    {
		    if (!a->runs.empty())
			    throw ExitCode{runEvalRuns(a->runs, a->names, a->json, a->markdown)};
		    if (a->gt.empty() || a->est.empty())
			    throw std::runtime_error("eval: give --gt and --est, or --runs");
		    throw ExitCode{runEval(*a)};
	    });
}
}  // namespace skidloc::app
