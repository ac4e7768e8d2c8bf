#pragma once
// Loading a pipeline config for any command: every section is validated, whichever the
// command uses (`dds:` too, without --dds), its plugins are loaded and the estimator classes
// it names must be registered.

#include <skidloc/pipeline/pipeline_config.h>

#include <string>

namespace skidloc::app
{
/** PipelineConfig::loadOrDefault(file), then the checks above; throws naming the file and key. */
pipeline::PipelineConfig loadPipelineConfig(const std::string& file);
}  // namespace skidloc::app
