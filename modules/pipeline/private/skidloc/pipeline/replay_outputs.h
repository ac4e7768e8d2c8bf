#pragma once
// What a run writes for each estimate: trajectory.tum, states.csv and estimates.rawlog (the
// input objects interleaved with CObservationSkidSteerState), all written atomically, on a
// thread of their own: the estimator's thread only hands over batches of what to write.

#include <skidloc/estimation/estimator_state.h>
#include <skidloc/io/atomic_file.h>
#include <skidloc/io/byte_sink.h>
#include <skidloc/io/tum_writer.h>
#include <skidloc/mrpt/CObservationSkidSteerState.h>
#include <skidloc/pipeline/read_ahead.h>

#include <mrpt/serialization/CArchive.h>
#include <mrpt/serialization/CSerializable.h>

#include <skidloc/io/channel.h>

#include <memory>
#include <string>
#include <vector>

namespace skidloc::pipeline
{
class ReplayOutputs
{
public:
	/** Opens the three files in `dir` (which must exist). `with_rawlog` false skips
	 *  estimates.rawlog. Throws std::runtime_error naming an unwritable file. */
	ReplayOutputs(const std::string& dir, bool with_rawlog);
	~ReplayOutputs();
	ReplayOutputs(const ReplayOutputs&) = delete;
	ReplayOutputs& operator=(const ReplayOutputs&) = delete;

	/** An input object, copied to estimates.rawlog: its stored bytes `raw` when given (then
	 *  the object itself is not kept), else the object serialised (kept until written: not
	 *  to be changed). */
	void input(const mrpt::serialization::CSerializable::Ptr& obj, const RawBytes& raw = {});
	/** One estimate: a TUM pose, a states.csv row, a state observation. */
	void estimate(const estimation::EstimatorState& st, bool slide);
	std::size_t estimates() const { return estimates_; }
	/** Input objects, once written, go back there instead of being destroyed here. */
	void recycleInputsTo(std::shared_ptr<ObjectRecycler> r) { recycler_ = std::move(r); }

	/** Writes what is pending, then flushes and renames all files onto their final names.
	 *  Throws the first I/O error of the writing thread. */
	void commit();

	static const char* statesCsvHeader();

private:
	io::TumWriter tum_;
	io::AtomicFile csv_;
	std::unique_ptr<io::AtomicFile> rawlog_;  ///< null without estimates.rawlog
	io::ByteSink rawlog_block_;  ///< a batch's objects, serialised, then written at once
	std::unique_ptr<mrpt::serialization::CArchive> archive_;  ///< into rawlog_block_
	std::string line_;                      ///< reused: no allocation per estimate
	CObservationSkidSteerState state_obs_;  ///< reused likewise

	struct Estimate
	{
		estimation::EstimatorState st;
		bool slide;
	};
	/** Where input k's bytes are: blocks[block][begin, end), or inputs[k] to serialise
	 *  when block is kSerialise. */
	struct RawSpan
	{
		static constexpr std::size_t kSerialise = ~std::size_t{0};
		std::size_t block = kSerialise, begin = 0, end = 0;
	};
	/** What the writer gets at once, in order: estimate k comes after the first
	 *  inputs_before[k] inputs. Inputs and estimates are kept apart so that an input costs a
	 *  pointer, not the room of an estimate. */
	struct Batch
	{
		std::vector<mrpt::serialization::CSerializable::Ptr> inputs;  ///< null when raw
		std::vector<RawSpan> raw;                                     ///< one per input
		/** The stored bytes of the inputs, a block per read-ahead batch (not per object). */
		std::vector<std::shared_ptr<const std::vector<char>>> blocks;
		std::vector<Estimate> estimates;
		std::vector<std::size_t> inputs_before;
		std::size_t size() const { return inputs.size() + estimates.size(); }
		void clear()
		{
			inputs.clear(), raw.clear(), blocks.clear(), estimates.clear();
			inputs_before.clear();
		}
		void reserve();  ///< room for a whole batch: no reallocation while filling
	};
	Batch batch_;  ///< filled by the estimator's thread
	std::size_t estimates_ = 0;
	/** Written batches, emptied, for the estimator's thread to fill again: a batch is too
	 *  large for glibc to recycle cheaply across threads (docs/results.md). Unbounded. */
	io::Channel<Batch> spare_;
	std::shared_ptr<ObjectRecycler> recycler_;  ///< set before the first hand-over
	/** The writing thread, behind a bounded channel; started at the first hand-over. */
	std::unique_ptr<io::ChannelWorker<Batch>> writer_;

	void handOver();
	void writeBatch(Batch& b);
	void write(const Batch& b);
	void writeEstimate(const estimation::EstimatorState& st, bool slide);
};
}  // namespace skidloc::pipeline
