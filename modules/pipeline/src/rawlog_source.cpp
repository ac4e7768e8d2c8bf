#include <skidloc/io/errors.h>
#include <skidloc/pipeline/progress.h>
#include <skidloc/pipeline/rawlog_source.h>
#include <skidloc/pipeline/run.h>

#include <chrono>
#include <cmath>
#include <thread>

namespace skidloc::pipeline
{
RawlogSource::RawlogSource(const RawlogSourceOptions& o)
    : opt_(o),
      reader_(o.path, o.max_object_mb << 20),
      // Reading starts now, while the pipeline is set up.
      ahead_(std::make_unique<ReadAhead>(reader_, 64, 4, o.keep_raw))
{
}

RawlogSource::~RawlogSource() = default;

SourceEnd RawlogSource::feed(PipelineRun& run, const std::atomic<bool>& stop)
{
	const auto t0 = std::chrono::steady_clock::now();
	Progress progress(opt_.progress, "replay");
	SourceEnd end;
	std::size_t objects = 0;
	double first_t = NAN;
	for (;;)
	{
		mrpt::serialization::CSerializable::Ptr obj;
		try
		{
			obj = ahead_->next();
		}
		catch (const io::TruncatedInput& e)
		{
			if (!opt_.allow_truncated)
			{
				progress.done();
				throw;
			}
			end.truncated = io::oneLine(e);
		}
		catch (...)
		{
			progress.done();
			throw;
		}
		if (!obj) break;
		run.handle(obj, ahead_->lastRaw());
		progress.update(++objects, run.lastTime());
		if (opt_.rate > 0 && std::isfinite(run.lastTime()))
		{
			// Paced: data time / rate since the first timestamp.
			if (std::isnan(first_t)) first_t = run.lastTime();
			std::this_thread::sleep_until(
			    t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
			             std::chrono::duration<double>((run.lastTime() - first_t) / opt_.rate)));
		}
		if (stop.load())
		{
			end.interrupted = true;
			break;
		}
	}
	progress.done();
	return end;
}
}  // namespace skidloc::pipeline
