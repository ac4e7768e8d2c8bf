#include <skidloc/io/errors.h>
#include <skidloc/pipeline/read_ahead.h>

#include <pthread.h>

#include <algorithm>

namespace skidloc::pipeline
{
ReadAhead::ReadAhead(io::RawlogReader& reader, std::size_t batch, std::size_t batches,
                     bool keep_raw)
    : reader_(reader),
      batch_size_(std::max<std::size_t>(1, batch)),
      capacity_(std::max<std::size_t>(1, batches)),
      keep_raw_(keep_raw),
      thread_([this] { produce(); })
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

bool ReadAhead::push(Batch&& b, std::vector<Ptr>& garbage)
{
	std::unique_lock<std::mutex> lk(m_);
	not_full_.wait(lk, [&] { return stopping_ || queue_.size() < capacity_; });
	if (stopping_) return false;
	queue_.push_back(std::move(b));
	const bool was_empty = queue_.size() == 1;
	garbage.swap(garbage_);
	lk.unlock();
	if (was_empty) not_empty_.notify_one();  // the consumer waits only on an empty queue
	return true;
}

void ReadAhead::produce()
{
	pthread_setname_np(pthread_self(), "skidloc-read");  // for top -H, perf, gdb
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
				if (!push(std::move(b), garbage) || b.end) return;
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
		push(std::move(b), garbage);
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
		std::unique_lock<std::mutex> lk(m_);
		not_empty_.wait(lk, [&] { return !queue_.empty(); });
		taken_.swap(queue_);
		for (auto& p : done_) garbage_.push_back(std::move(p));
		lk.unlock();
		done_.clear();
		not_full_.notify_one();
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
