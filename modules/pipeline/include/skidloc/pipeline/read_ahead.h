#pragma once
// Reads a rawlog in its own thread, a bounded number of objects ahead of the consumer, so
// that decompressing and deserialising overlaps with estimation on a multi-core machine.
// Objects, the end of the file and read errors arrive in file order.
//
// Two costs of a naive queue are avoided (docs/results.md, "Replay speed"): objects cross in
// batches, one lock and at most one wake-up per batch; and objects the consumer is done with
// go back to the reading thread to be destroyed there, so that glibc's allocator frees them
// into the arena they came from without taking its lock against the thread allocating in it.

#include <skidloc/io/channel.h>
#include <skidloc/io/rawlog_reader.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

namespace skidloc::pipeline
{
/** Objects handed back, by any thread, to be destroyed on the reading thread. Shared, as a
 *  writer may hold objects after the ReadAhead is gone: what is left then is destroyed with
 *  the last owner of the recycler. */
class ObjectRecycler
{
public:
	using Ptr = mrpt::serialization::CSerializable::Ptr;
	/** Moves the objects of `objs` in (null entries are skipped), leaving it empty with its
	 *  capacity (the caller's batch is filled again). */
	void put(std::vector<Ptr>& objs)
	{
		objs.erase(std::remove(objs.begin(), objs.end(), nullptr), objs.end());
		bin_.pushAll(objs);
	}
	/** Appends everything handed back so far to `out`. */
	void takeAll(std::vector<Ptr>& out) { bin_.tryPopAll(out); }

private:
	io::Channel<Ptr> bin_;  ///< unbounded
};

/** An object's bytes as stored in the rawlog: [begin, end) of a block that the objects of one
 *  batch share. Empty (no block) when they were not kept. */
struct RawBytes
{
	std::shared_ptr<const std::vector<char>> block;
	std::size_t begin = 0, end = 0;
	explicit operator bool() const { return block != nullptr; }
};

class ReadAhead
{
public:
	/** Reads up to `batches` batches of `batch` objects ahead (a batch also ends after
	 *  kBatchBytes of data, so that large objects do not pile up). With `keep_raw`, also keeps
	 *  each object's bytes as stored in the file (lastRaw()). */
	explicit ReadAhead(io::RawlogReader& reader, std::size_t batch = 64, std::size_t batches = 4,
	                   bool keep_raw = false);
	/** Stops the reading thread (if still running) and joins it. */
	~ReadAhead();
	ReadAhead(const ReadAhead&) = delete;
	ReadAhead& operator=(const ReadAhead&) = delete;

	static constexpr std::uint64_t kBatchBytes = 16u << 20;

	/** The next object, nullptr at a clean end; rethrows the reader's error as io::InputError
	 *  (io::TruncatedInput) when it reaches the object where reading failed. The previous object's
	 * reference held here is released to the reading thread. */
	mrpt::serialization::CSerializable::Ptr next();
	/** The stored bytes of the object next() returned last (empty without keep_raw). */
	RawBytes lastRaw() const;

	/** Where others holding objects from next() hand them back when done, so that they too
	 *  are destroyed on the reading thread. */
	std::shared_ptr<ObjectRecycler> recycler() const { return recycler_; }

private:
	using Ptr = mrpt::serialization::CSerializable::Ptr;
	struct Batch
	{
		std::vector<Ptr> objs;
		std::shared_ptr<std::vector<char>> raw;  ///< with keep_raw: the objects' bytes, in order
		std::vector<std::size_t> raw_end;        ///< where each object's bytes end in *raw
		bool end = false;                        ///< the file ends after objs
		std::string error;                       ///< non-empty: reading failed after objs
		bool truncated = false;                  ///< the error is the file ending early
	};
	io::RawlogReader& reader_;
	const std::size_t batch_size_;
	const bool keep_raw_;

	io::Channel<Batch> batches_;  ///< bounded: back-pressure on the reading thread

	// The consumer's side, outside the lock.
	std::vector<Batch> taken_;
	std::size_t batch_pos_ = 0, obj_pos_ = 0;
	std::vector<Ptr> done_;  ///< references the consumer has finished with
	bool finished_ = false;
	/** The consumer's finished objects and others' (recycler()), destroyed when reading. */
	const std::shared_ptr<ObjectRecycler> recycler_ = std::make_shared<ObjectRecycler>();

	io::WorkerThread thread_;  ///< last: started once everything above is constructed

	void produce();
};
}  // namespace skidloc::pipeline
