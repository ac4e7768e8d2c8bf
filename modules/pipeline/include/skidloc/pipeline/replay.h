#pragma once
// The header's earlier name: the run is in skidloc/pipeline/run.h (PipelineRun, runPipeline(),
// runReplay(), RunResult), kept for code written against it.
#include <skidloc/pipeline/run.h>

namespace skidloc::pipeline
{
using ReplayResult = RunResult;  ///< the earlier name of RunResult
}  // namespace skidloc::pipeline
