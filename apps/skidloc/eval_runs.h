#pragma once
#include <string>
#include <vector>

namespace skidloc::app
{
/** `skidloc eval --runs DIR...`: every replay folder against the ground truth beside its
 *  rawlog, then statistics over the runs. Prints JSON, one Markdown row (named `name`) or
 *  text; returns the exit code. */
int runEvalRuns(const std::vector<std::string>& dirs, const std::string& name, bool json,
                bool markdown);
}  // namespace skidloc::app
