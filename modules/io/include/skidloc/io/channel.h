#pragma once
// The one queue of skidloc's pipeline: a channel between threads, bounded or not, with
// shutdown, error propagation, and back-pressure or drop-and-count when full; and
// ChannelWorker, a channel drained by a thread of its own. The read-ahead, the output writers
// and the mapping thread are built on these (issue 17: they used to be three hand-written
// queues with three different shutdown and error rules).
//
// Rules, the same for every user:
//  - Items come out in the order they went in. pop() and popAll() wait for an item.
//  - close(): no more items; the consumer drains what is queued, then pop() returns false.
//  - fail(e) / cancel(): stop now. What is queued is destroyed, every waiting thread wakes,
//    later pushes are refused (Push::Closed) and pops return false; error() gives e.
//  - A full channel makes push() wait (WhenFull::Wait: back-pressure, for replay, whose result
//    must not depend on speed) or drop the new item and count it (WhenFull::Drop: live).
//  - One consumer. Wake-ups cost: a consumer is woken only when the channel goes from empty
//    to not empty, producers only when it was full, so a batch costs one lock and at most one
//    wake-up on each side.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace skidloc::io
{
enum class WhenFull
{
	Wait,  ///< push() waits for room
	Drop   ///< push() drops the new item and counts it (dropped())
};

template <class T>
class Channel
{
public:
	enum class Push
	{
		Ok,
		Dropped,  ///< full, with WhenFull::Drop
		Closed    ///< closed, failed or cancelled: the item was not taken
	};

	/** `capacity` 0: unbounded (push() never waits or drops). */
	explicit Channel(std::size_t capacity = 0, WhenFull when_full = WhenFull::Wait)
	    : capacity_(capacity), when_full_(when_full)
	{
	}
	Channel(const Channel&) = delete;
	Channel& operator=(const Channel&) = delete;

	Push push(T&& v)
	{
		std::unique_lock<std::mutex> l(m_);
		if (!roomFor(l)) return closed_ ? Push::Closed : Push::Dropped;
		const bool was_empty = q_.empty();
		q_.push_back(std::move(v));
		return wakeConsumer(l, was_empty), Push::Ok;
	}

	/** Moves every item of `v` in under one lock (bounded channels: as for push(), item by
	 *  item), leaving `v` empty with its capacity. */
	Push pushAll(std::vector<T>& v)
	{
		Push r = Push::Ok;
		std::unique_lock<std::mutex> l(m_);
		const bool was_empty = q_.empty();
		for (auto& x : v)
		{
			if (!roomFor(l))
			{
				r = closed_ ? Push::Closed : Push::Dropped;
				if (closed_) break;
				continue;
			}
			q_.push_back(std::move(x));
		}
		v.clear();
		return wakeConsumer(l, was_empty && !q_.empty()), r;
	}

	/** Waits for an item; false once closed and drained, or failed. */
	bool pop(T& out)
	{
		std::unique_lock<std::mutex> l(m_);
		if (!waitForItem(l)) return false;
		const bool was_full = full();
		out = std::move(q_.front());
		q_.pop_front();
		wakeProducers(l, was_full);
		return true;
	}

	/** Waits for an item, then appends every queued item to `out`; false as pop(). */
	bool popAll(std::vector<T>& out)
	{
		std::unique_lock<std::mutex> l(m_);
		if (!waitForItem(l)) return false;
		takeAll(l, out);
		return true;
	}

	/** Appends what is queued now to `out`, without waiting; the number taken. */
	std::size_t tryPopAll(std::vector<T>& out)
	{
		std::unique_lock<std::mutex> l(m_);
		return takeAll(l, out);
	}

	/** The front item, if any, without waiting. */
	bool tryPop(T& out)
	{
		std::unique_lock<std::mutex> l(m_);
		if (q_.empty()) return false;
		const bool was_full = full();
		out = std::move(q_.front());
		q_.pop_front();
		wakeProducers(l, was_full);
		return true;
	}

	void close()
	{
		std::lock_guard<std::mutex> l(m_);
		closed_ = true;
		not_empty_.notify_all();
		not_full_.notify_all();
	}

	/** Stops now with `e` (null: cancelled, no error). The queued items are destroyed here. */
	void fail(std::exception_ptr e)
	{
		std::deque<T> gone;
		{
			std::lock_guard<std::mutex> l(m_);
			closed_ = cancelled_ = true;
			if (!error_) error_ = std::move(e);
			gone.swap(q_);
			not_empty_.notify_all();
			not_full_.notify_all();
		}
	}
	void cancel() { fail(nullptr); }

	std::exception_ptr error() const
	{
		std::lock_guard<std::mutex> l(m_);
		return error_;
	}
	/** Items dropped because the channel was full (WhenFull::Drop). */
	std::size_t dropped() const
	{
		std::lock_guard<std::mutex> l(m_);
		return dropped_;
	}
	std::size_t size() const
	{
		std::lock_guard<std::mutex> l(m_);
		return q_.size();
	}

private:
	const std::size_t capacity_;
	const WhenFull when_full_;
	mutable std::mutex m_;
	std::condition_variable not_empty_, not_full_;
	std::deque<T> q_;
	bool closed_ = false, cancelled_ = false;
	std::exception_ptr error_;
	std::size_t dropped_ = 0;

	bool full() const { return capacity_ && q_.size() >= capacity_; }

	/** True if one more item may go in now (after waiting, with WhenFull::Wait). */
	bool roomFor(std::unique_lock<std::mutex>& l)
	{
		if (closed_) return false;
		if (!full()) return true;
		if (when_full_ == WhenFull::Drop) return ++dropped_, false;
		not_full_.wait(l, [&] { return closed_ || !full(); });
		return !closed_;
	}
	bool waitForItem(std::unique_lock<std::mutex>& l)
	{
		not_empty_.wait(l, [&] { return !q_.empty() || closed_; });
		return !q_.empty() && !cancelled_;
	}
	std::size_t takeAll(std::unique_lock<std::mutex>& l, std::vector<T>& out)
	{
		const bool was_full = full();
		const std::size_t n = q_.size();
		for (auto& x : q_) out.push_back(std::move(x));
		q_.clear();
		wakeProducers(l, was_full);
		return n;
	}
	/** The consumer waits only on an empty channel: wake it when the first item arrives. */
	void wakeConsumer(std::unique_lock<std::mutex>& l, bool first)
	{
		l.unlock();
		if (first) not_empty_.notify_one();
	}
	/** Producers wait only on a full channel. */
	void wakeProducers(std::unique_lock<std::mutex>& l, bool was_full)
	{
		l.unlock();
		if (was_full) not_full_.notify_all();
	}
};

/** A named thread that runs `body` once and keeps what it threw; joined on destruction. */
class WorkerThread
{
public:
	WorkerThread() = default;
	/** `name` (at most 15 characters) is what top -H, perf and gdb show. */
	WorkerThread(std::string name, std::function<void()> body)
	{
		start(std::move(name), std::move(body));
	}
	~WorkerThread() { join(); }
	WorkerThread(const WorkerThread&) = delete;
	WorkerThread& operator=(const WorkerThread&) = delete;

	void start(std::string name, std::function<void()> body);
	bool running() const { return thread_.joinable(); }
	/** Waits for the body to return; what it threw (null if nothing). */
	std::exception_ptr join();

private:
	std::thread thread_;
	std::exception_ptr error_;
};

/** A channel drained by a thread of its own, which calls `handle` on each item in order. An
 *  exception from `handle` stops the worker: the channel fails with it (what is queued is
 *  dropped, pushes are refused) and finish() rethrows it. */
template <class T>
class ChannelWorker
{
public:
	using Push = typename Channel<T>::Push;

	ChannelWorker(std::string name, std::size_t capacity, WhenFull when_full,
	              std::function<void(T&)> handle)
	    : channel_(capacity, when_full), handle_(std::move(handle))
	{
		thread_.start(std::move(name), [this] { run(); });
	}
	/** Stops without draining (the run is being abandoned) and joins. */
	~ChannelWorker()
	{
		channel_.cancel();
		thread_.join();
	}
	ChannelWorker(const ChannelWorker&) = delete;
	ChannelWorker& operator=(const ChannelWorker&) = delete;

	Push push(T&& v) { return channel_.push(std::move(v)); }
	/** Lets the worker handle what is queued, joins it and rethrows what `handle` threw. */
	void finish()
	{
		channel_.close();
		thread_.join();
		if (auto e = channel_.error()) std::rethrow_exception(e);
	}
	std::size_t dropped() const { return channel_.dropped(); }
	Channel<T>& channel() { return channel_; }

private:
	Channel<T> channel_;
	std::function<void(T&)> handle_;
	WorkerThread thread_;  ///< last: joined before the members it uses go

	void run()
	{
		try
		{
			// Each item is released before waiting for the next.
			for (T item; channel_.pop(item); item = T{}) handle_(item);
		}
		catch (...)
		{
			channel_.fail(std::current_exception());
		}
	}
};
}  // namespace skidloc::io
