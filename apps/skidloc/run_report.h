#pragma once
// What `replay` and `live` say on stderr at the end of a run: the same for both.

#include <skidloc/pipeline/run.h>

#include <string>

namespace skidloc::app
{
/** A failed run: throws its one error line (its warnings are in summary.json). Otherwise
 *  prints each warning as "skidloc: warning: ...". */
void reportErrorOrWarnings(const pipeline::RunResult& res);
/** "[tag] N poses, K samples skipped, A slide alerts, M scans mapped; outputs in OUT/". */
void reportRun(const std::string& tag, const pipeline::RunResult& res, const std::string& out);
}  // namespace skidloc::app
