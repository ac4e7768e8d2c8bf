#include <skidloc/eval/pose_error.h>
#include <skidloc/eval/run_evaluation.h>
#include <skidloc/io/csv_table.h>
#include <skidloc/io/errors.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <regex>
#include <stdexcept>

namespace skidloc::eval
{
namespace
{
/** Scenario and seed from X.slides.json, else from the first line of X.gt.tum
 *  ("# ground truth of NAME (seed N): ..."). */
void readScenario(const RunFiles& f, RunEvaluation& r)
{
	if (!f.slides_json.empty())
	{
		std::ifstream in(f.slides_json);
		const auto j = nlohmann::json::parse(in, nullptr, false);
		if (!j.is_discarded() && j.contains("scenario") && j["scenario"].is_string())
		{
			r.scenario = j["scenario"].get<std::string>();
			if (j.contains("seed") && j["seed"].is_number_integer())
				r.seed = j["seed"].get<long long>();
			return;
		}
	}
	std::ifstream in(f.gt_tum);
	std::string line;
	std::getline(in, line);
	std::smatch m;
	if (std::regex_search(line, m, std::regex(R"(ground truth of (\S+) \(seed (\d+)\))")))
		r.scenario = m[1], r.seed = std::stoll(m[2]);
}

void yawErrors(const std::vector<PoseError>& errors, RunEvaluation& r)
{
	if (errors.empty()) throw std::invalid_argument(r.files.dir + ": no yaw samples to compare");
	r.final_yaw_error = std::abs(errors.back().e.z());
	r.max_yaw_error = 0;
	for (const auto& e : errors) r.max_yaw_error = std::max(r.max_yaw_error, std::abs(e.e.z()));
}
}  // namespace

RunEvaluation RunEvaluation::of(const RunFiles& f)
{
	RunEvaluation r;
	r.files = f;
	readScenario(f, r);
	const auto gt = io::readTum(f.gt_tum), est = io::readTum(f.trajectory);
	r.trajectory = compareTrajectories(gt, est, Alignment::None, 1.0);
	if (!f.truth_csv.empty() && !f.states.empty())
	{
		const auto states = io::CsvTable::read(f.states);
		const auto errors = poseErrors(states, io::CsvTable::read(f.truth_csv));
		r.yaw_source = "truth.csv";
		yawErrors(errors, r);
		if (hasPoseCovariance(states))
		{
			r.nees = NeesSeries::of(errors);
			r.nees_stats = NeesStats::of(*r.nees);
		}
	}
	else
	{
		r.yaw_source = "gt.tum";
		yawErrors(poseErrors(gt, est), r);
	}
	if (!f.slides_json.empty() && !f.alerts.empty())
		r.slides = scoreSlides(readSlides(f.slides_json), readAlerts(f.alerts),
		                       gt.back().t - gt.front().t);
	return r;
}
}  // namespace skidloc::eval
