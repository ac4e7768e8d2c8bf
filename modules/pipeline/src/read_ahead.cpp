#include <skidloc/io/errors.h>
#include <skidloc/pipeline/read_ahead.h>

namespace skidloc::pipeline
{
ReadAhead::ReadAhead(io::RawlogReader& reader, std::size_t capacity)
    : reader_(reader), capacity_(capacity), thread_([this] { produce(); })
{
}

ReadAhead::~ReadAhead()
{
	{
		std::lock_guard<std::mutex> lk(m_);
		stopping_ = true;
	}
	not_full_.notify_all();
	thread_.join();
}

void ReadAhead::push(Item item)
{
	std::unique_lock<std::mutex> lk(m_);
	not_full_.wait(lk, [&] { return stopping_ || queue_.size() < capacity_; });
	if (stopping_) return;
	queue_.push_back(std::move(item));
	const bool was_empty = queue_.size() == 1;
	lk.unlock();
	if (was_empty) not_empty_.notify_one();  // the consumer waits only on an empty queue
}

void ReadAhead::produce()
{
	try
	{
		for (;;)
		{
			{
				std::lock_guard<std::mutex> lk(m_);
				if (stopping_) return;
			}
			auto obj = reader_.next();
			const bool end = !obj;
			push({std::move(obj), {}});
			if (end) return;
		}
	}
	catch (const std::exception& e)
	{
		push({nullptr, io::oneLine(e)});
	}
}

mrpt::serialization::CSerializable::Ptr ReadAhead::next()
{
	if (taken_.empty())
	{
		// Everything read so far at once: one lock and one wake-up per batch, not per object.
		std::unique_lock<std::mutex> lk(m_);
		not_empty_.wait(lk, [&] { return !queue_.empty(); });
		taken_.swap(queue_);
		lk.unlock();
		not_full_.notify_one();
	}
	Item item = std::move(taken_.front());
	taken_.pop_front();
	if (!item.error.empty()) throw io::InputError(item.error);
	return item.obj;
}
}  // namespace skidloc::pipeline
