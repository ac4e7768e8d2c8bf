// runPipeline(): a source through a PipelineRun, the run's status, summary.json and the commit
// of its outputs, the same for replay and live; runReplay(): the same on a RawlogSource.
#include <skidloc/io/atomic_file.h>
#include <skidloc/io/errors.h>
#include <skidloc/pipeline/output_folder.h>
#include <skidloc/pipeline/rawlog_source.h>
#include <skidloc/pipeline/run.h>

#include <chrono>

namespace skidloc::pipeline
{
RunResult runPipeline(Source& source, const PipelineOptions& options, const std::atomic<bool>& stop)
{
	const auto t0 = std::chrono::steady_clock::now();
	const EarlierOutputs earlier(options.out_dir);
	PipelineOptions opt = options;
	opt.stop = &stop;  // also ends the mapper's backlog
	PipelineRun run(opt, source);

	RunResult res;
	SourceEnd end;
	try
	{
		end = source.feed(run, stop);
		res.interrupted = end.interrupted;
		run.finish();
		if (!res.interrupted && source.complete() && !run.hasMotionSource() && !opt.static_pose)
			res.error = source.name() +
			            ": no motion source: the rawlog holds no CObservationOdometry, "
			            "CActionSkidSteerMovement or CActionRobotMovement2D";
	}
	catch (const std::exception& e)
	{
		res.error = io::oneLine(e);  // sources' errors already name the file and object
		try
		{
			run.finish();
		}
		catch (const std::exception&)
		{
			// the first error is the one to report
		}
	}
	res.fallback = run.fellBackTo();

	const double wall =
	    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
	const std::string status = !res.error.empty()      ? "error"
	                           : res.interrupted       ? "interrupted"
	                           : end.truncated.empty() ? "ok"
	                                                   : "truncated";
	res.summary = run.summary(wall, status, res.error);
	res.duration = run.duration();
	res.wheel_samples = run.wheelSamples();
	res.warnings = run.warnings();
	source.addToSummary(res.summary);
	const auto warn = [&res](const std::string& w)
	{
		res.summary["warnings"].push_back(w);
		res.warnings.push_back(w);
	};
	if (!end.truncated.empty())
		warn(end.truncated + " (--allow-truncated: the data before is used)");
	run.commitOutputs();
	for (const auto& w : earlier.notRewritten()) warn(w);
	io::writeFileAtomically(
	    opt.out_dir + "/summary.json",
	    res.summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
	return res;
}

RunResult runReplay(const ReplayOptions& options, const std::atomic<bool>& stop)
{
	RawlogSourceOptions ro;
	ro.path = options.rawlog;
	ro.progress = options.progress;
	ro.rate = options.rate;
	ro.max_object_mb = options.max_object_mb;
	ro.allow_truncated = options.allow_truncated;
	ro.keep_raw = options.write_estimates_rawlog;  // estimates.rawlog repeats objects as stored
	RawlogSource source(ro);
	return runPipeline(source, options, stop);
}
}  // namespace skidloc::pipeline
