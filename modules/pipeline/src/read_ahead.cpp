#include <skidloc/io/errors.h>
#include <skidloc/pipeline/read_ahead.h>

#include <algorithm>

namespace skidloc::pipeline
{
ReadAhead::ReadAhead(io::RawlogReader& reader, std::size_t batch, std::size_t batches,
                     bool keep_raw)
    : reader_(reader),
      batch_size_(std::max<std::size_t>(1, batch)),
      keep_raw_(keep_raw),
      batches_(std::max<std::size_t>(1, batches))
{
	thread_.start("skidloc-read", [this] { produce(); });
}

ReadAhead::~ReadAhead()
{
	batches_.cancel();  // wakes the reading thread if it waits for room
	thread_.join();
}

void ReadAhead::produce()
{
	using Push = io::Channel<Batch>::Push;
	std::vector<Ptr> garbage;
	Batch b;
	const auto fresh = [&]
	{
		b = Batch{};
		b.objs.reserve(batch_size_);
		if (!keep_raw_) return;
		b.raw = std::make_shared<std::vector<char>>();
		b.raw->reserve(batch_size_ * 1024);  // grows for larger objects
		b.raw_end.reserve(batch_size_);
	};
	fresh();
	// The first batch is small, so that the consumer starts while the reader reads on.
	std::size_t limit = std::min<std::size_t>(batch_size_, 8);
	std::uint64_t batch_start = 0;
	try
	{
		for (;;)
		{
			auto obj = b.raw ? reader_.next(*b.raw) : reader_.next();
			b.end = !obj;
			if (obj)
			{
				b.objs.push_back(std::move(obj));
				if (b.raw) b.raw_end.push_back(b.raw->size());
			}
			if (b.end || b.objs.size() >= limit || reader_.bytesRead() - batch_start >= kBatchBytes)
			{
				batch_start = reader_.bytesRead();
				const bool end = b.end;
				if (batches_.push(std::move(b)) != Push::Ok || end) return;
				limit = batch_size_;
				recycler_->takeAll(garbage);
				garbage.clear();  // destroyed here, in the thread that allocated them
				fresh();
			}
		}
	}
	catch (const std::exception& e)
	{
		b.error = io::oneLine(e);
		b.truncated = dynamic_cast<const io::TruncatedInput*>(&e) != nullptr;
		batches_.push(std::move(b));  // in order: after the objects read before the error
	}
}

mrpt::serialization::CSerializable::Ptr ReadAhead::next()
{
	if (finished_) return nullptr;
	while (batch_pos_ == taken_.size() || obj_pos_ == taken_[batch_pos_].objs.size())
	{
		if (batch_pos_ < taken_.size())
		{
			// The current batch is used up: its end or error comes before the next batch.
			const Batch& b = taken_[batch_pos_];
			if (!b.error.empty() || b.end)
			{
				finished_ = true;
				if (b.truncated) throw io::TruncatedInput(b.error);
				if (!b.error.empty()) throw io::InputError(b.error);
				return nullptr;
			}
			++batch_pos_, obj_pos_ = 0;
			continue;
		}
		// Everything read so far at once: one lock and one wake-up per batch, not per object.
		taken_.clear(), batch_pos_ = 0, obj_pos_ = 0;
		recycler_->put(done_);
		if (!batches_.popAll(taken_))
		{
			// The reading thread ends with an end or error batch: only a bug gets here.
			finished_ = true;
			throw io::InputError("rawlog read-ahead stopped without an end");
		}
	}
	Ptr& slot = taken_[batch_pos_].objs[obj_pos_++];
	Ptr obj = slot;
	done_.push_back(std::move(slot));
	return obj;
}

RawBytes ReadAhead::lastRaw() const
{
	if (finished_ || batch_pos_ >= taken_.size() || obj_pos_ == 0) return {};
	const Batch& b = taken_[batch_pos_];
	if (!b.raw) return {};
	const std::size_t k = obj_pos_ - 1;
	return {b.raw, k == 0 ? 0 : b.raw_end[k - 1], b.raw_end[k]};
}
}  // namespace skidloc::pipeline
