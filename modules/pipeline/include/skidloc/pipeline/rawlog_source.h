#pragma once
// `replay`'s source: an MRPT rawlog, read ahead on a thread of its own (read_ahead.h), paced
// to the data's time when asked, with a progress line.

#include <skidloc/io/rawlog_reader.h>
#include <skidloc/pipeline/read_ahead.h>
#include <skidloc/pipeline/source.h>

#include <memory>
#include <string>

namespace skidloc::pipeline
{
struct RawlogSourceOptions
{
	std::string path;
	bool progress = false;            ///< progress line on stderr (a terminal only)
	double rate = 0;                  ///< pace to data time / rate (1: real time); 0: at once
	std::size_t max_object_mb = 256;  ///< memory one object may take while read [MB]
	bool allow_truncated = false;     ///< a file that ends early ends the data, with a warning
	bool keep_raw = false;  ///< hand each object's stored bytes on (estimates.rawlog repeats them)
};

class RawlogSource : public Source
{
public:
	/** Opens the rawlog and starts reading ahead. Throws io::InputError naming the file. */
	explicit RawlogSource(const RawlogSourceOptions& o);
	~RawlogSource() override;

	std::string summaryKey() const override { return "rawlog"; }
	std::string name() const override { return opt_.path; }
	bool live() const override { return false; }
	bool complete() const override { return true; }
	SourceEnd feed(PipelineRun& run, const std::atomic<bool>& stop) override;
	std::shared_ptr<ObjectRecycler> recycler() const override { return ahead_->recycler(); }

private:
	const RawlogSourceOptions opt_;
	io::RawlogReader reader_;
	std::unique_ptr<ReadAhead> ahead_;  ///< after reader_, which it reads
};
}  // namespace skidloc::pipeline
