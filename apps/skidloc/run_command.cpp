// `skidloc run --config F`: the config's `source:` through its estimator and stages. `replay`
// is this run with a skidloc::RawlogSource of its flags, `live` with a skidloc::DdsSource.

#include "run_command.h"

#include "config_loading.h"
#include "run_report.h"
#include "signals.h"

#include <skidloc/pipeline/configurable_source.h>
#include <skidloc/pipeline/plugins.h>
#include <skidloc/pipeline/run.h>

#include <memory>

namespace skidloc::app
{
namespace
{
struct RunArgs
{
	std::string config, out = "out", plugins;
	bool no_map = false, quiet = false;
};

int runRun(const RunArgs& a)
{
	pipeline::loadPlugins(pipeline::splitList(a.plugins));
	pipeline::PipelineOptions opt;
	opt.config = loadPipelineConfig(a.config);
	pipeline::loadPlugins(opt.config.plugins);
	opt.out_dir = a.out;
	opt.map = !a.no_map;
	const auto source = pipeline::createSource(opt.config, opt);
	const auto res = pipeline::runPipeline(*source, opt, stopRequested());
	reportErrorOrWarnings(res);
	if (!a.quiet) reportRun("run", res, a.out);
	return 0;
}
}  // namespace

void addRunCommand(CLI::App& app)
{
	auto args = std::make_shared<RunArgs>();
	auto* cmd = app.add_subcommand(
	    "run",
	    "Run what a config file describes: its `source:` (where the data comes from), its "
	    "estimator and its stages, into OUT/ (the same files and summary.json as replay).\n"
	    "  source: {class_name: skidloc::RawlogSource, params: {path: X.rawlog}}\n"
	    "    params: path (relative to the config's folder), rate (0: at once, 1: real time), "
	    "max_object_mb (256), allow_truncated (false), progress (false)\n"
	    "  source: {class_name: skidloc::DdsSource, params: {idle_exit: 0, quiet: false}}\n"
	    "    the `dds:` section's topics, domain and profile; add {class_name: "
	    "skidloc::DdsPublisher} to `stages:` to publish\n"
	    "`replay` is `run` with a skidloc::RawlogSource made of its flags, `live` with a "
	    "skidloc::DdsSource and the DDS publisher.");
	cmd->add_option("--config", args->config,
	                "Pipeline YAML with a `source:` entry (and robot, estimator, monitor, "
	                "mapping, `pipeline:`, `stages:` as for replay)")
	    ->required()
	    ->check(CLI::ExistingFile);
	cmd->add_option("--out", args->out, "Output folder (created if missing)")
	    ->capture_default_str();
	cmd->add_option("--plugins", args->plugins,
	                "Comma-separated shared libraries to load first (they may register "
	                "sources, estimators, stages or observation classes)");
	cmd->add_flag("--no-map", args->no_map,
	              "Do not build the OctoMap (no map.ot, map.bt, occupancy.csv)");
	cmd->add_flag("--quiet", args->quiet, "No summary line on stderr");
	cmd->callback([args]() { throw ExitCode{runRun(*args)}; });
}
}  // namespace skidloc::app
