#pragma once
// What `eval --runs` prints: the runs and their summary as JSON, plain text or one Markdown
// table row.

#include <skidloc/eval/run_evaluation.h>
#include <skidloc/eval/run_set_summary.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace skidloc::eval
{
/** {"runs": [...], "summary": {...}}; NaN values (nothing to summarise) are null. */
nlohmann::ordered_json runsToJson(const std::vector<RunEvaluation>& runs,
                                  const RunSetSummary& summary);

/** One line per run, then the summary (median / p90 / mean of each quantity). */
std::string runsToText(const std::vector<RunEvaluation>& runs, const RunSetSummary& summary);

/** "| name | n | ATE median | ATE p90 | drift median | final yaw median | max yaw p90 | NEES
 *  median | N-run NEES | precision | recall |"; "–" where there is nothing to show. */
std::string runsToMarkdownRow(const std::string& name, const RunSetSummary& summary);
}  // namespace skidloc::eval
