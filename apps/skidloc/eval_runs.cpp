#include "eval_runs.h"

#include <skidloc/eval/run_evaluation.h>
#include <skidloc/eval/run_report.h>
#include <skidloc/eval/run_set_summary.h>

#include <iostream>
#include <stdexcept>

namespace skidloc::app
{
int runEvalRuns(const std::vector<std::string>& dirs, const std::string& name, bool json,
                bool markdown)
{
	std::vector<eval::RunEvaluation> runs;
	for (const auto& d : dirs)
	{
		try
		{
			runs.push_back(eval::RunEvaluation::of(eval::RunFiles::locate(d)));
		}
		catch (const std::invalid_argument& e)
		{
			throw std::runtime_error(d + ": " + e.what());
		}
	}
	const auto summary = eval::RunSetSummary::of(runs);
	if (json)
		std::cout << eval::runsToJson(runs, summary).dump(2) << "\n";
	else if (markdown)
		std::cout << eval::runsToMarkdownRow(name.empty() ? "runs" : name, summary);
	else
		std::cout << eval::runsToText(runs, summary);
	return 0;
}
}  // namespace skidloc::app
