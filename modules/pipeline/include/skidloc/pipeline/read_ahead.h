#pragma once
// Reads a rawlog in its own thread, a bounded number of objects ahead of the consumer, so
// that decompressing and deserialising overlaps with estimation on a multi-core machine.
// Objects, the end of the file and read errors arrive in file order.

#include <skidloc/io/rawlog_reader.h>

#include <condition_variable>
#include <deque>
#include <mutex>
#include <string>
#include <thread>

namespace skidloc::pipeline
{
class ReadAhead
{
public:
	ReadAhead(io::RawlogReader& reader, std::size_t capacity = 64);
	/** Stops the reading thread (if still running) and joins it. */
	~ReadAhead();
	ReadAhead(const ReadAhead&) = delete;
	ReadAhead& operator=(const ReadAhead&) = delete;

	/** The next object, nullptr at a clean end; rethrows the reader's error as io::InputError
	 *  when it reaches the object where reading failed. */
	mrpt::serialization::CSerializable::Ptr next();

private:
	struct Item
	{
		mrpt::serialization::CSerializable::Ptr obj;
		std::string error;  ///< non-empty: reading failed here
	};
	io::RawlogReader& reader_;
	std::size_t capacity_;
	std::deque<Item> queue_;
	std::deque<Item> taken_;  ///< the consumer's batch, outside the lock
	std::mutex m_;
	std::condition_variable not_empty_, not_full_;
	bool stopping_ = false;
	std::thread thread_;

	void produce();
	void push(Item item);
};
}  // namespace skidloc::pipeline
