// io::Channel and io::ChannelWorker, the pipeline's one queue: order, back-pressure,
// drop-and-count, close, failure, a worker that throws, and shutdown under load.

#include <skidloc/io/channel.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <thread>

using namespace skidloc::io;
using namespace std::chrono_literals;

TEST(Channel, KeepsOrderUnderBackPressure)
{
	Channel<int> c(3);  // much smaller than what goes through: the producer waits often
	constexpr int kN = 100000;
	std::thread producer(
	    [&]
	    {
		    for (int i = 0; i < kN; ++i) ASSERT_EQ(c.push(int(i)), Channel<int>::Push::Ok);
		    c.close();
	    });
	int next = 0, batches = 0;
	std::vector<int> got;
	while (c.popAll(got))
	{
		ASSERT_LE(got.size(), 3u);  // never more than the capacity queued
		for (int v : got) ASSERT_EQ(v, next++);
		got.clear();
		++batches;
	}
	producer.join();
	EXPECT_EQ(next, kN);
	EXPECT_GT(batches, 0);
	EXPECT_EQ(c.dropped(), 0u);
}

TEST(Channel, DropPolicyCountsWhatDidNotFit)
{
	Channel<int> c(2, WhenFull::Drop);
	using P = Channel<int>::Push;
	EXPECT_EQ(c.push(1), P::Ok);
	EXPECT_EQ(c.push(2), P::Ok);
	EXPECT_EQ(c.push(3), P::Dropped);
	EXPECT_EQ(c.push(4), P::Dropped);
	EXPECT_EQ(c.dropped(), 2u);
	int v = 0;
	ASSERT_TRUE(c.tryPop(v));
	EXPECT_EQ(v, 1);  // the oldest stay, the new ones are dropped
	EXPECT_EQ(c.push(5), P::Ok);
	std::vector<int> rest;
	EXPECT_EQ(c.tryPopAll(rest), 2u);
	EXPECT_EQ(rest, (std::vector<int>{2, 5}));
}

TEST(Channel, CloseDrainsThenEnds)
{
	Channel<std::string> c;  // unbounded
	for (const char* s : {"a", "b", "c"}) c.push(s);
	c.close();
	EXPECT_EQ(c.push("d"), Channel<std::string>::Push::Closed);
	std::string s, all;
	while (c.pop(s)) all += s;
	EXPECT_EQ(all, "abc");
	EXPECT_FALSE(c.pop(s));
	EXPECT_EQ(c.error(), nullptr);
}

TEST(Channel, PushAllMovesEverythingUnderOneCall)
{
	Channel<std::unique_ptr<int>> c;
	std::vector<std::unique_ptr<int>> v;
	for (int i = 0; i < 5; ++i) v.push_back(std::make_unique<int>(i));
	EXPECT_EQ(c.pushAll(v), Channel<std::unique_ptr<int>>::Push::Ok);
	EXPECT_TRUE(v.empty());
	std::vector<std::unique_ptr<int>> out;
	ASSERT_TRUE(c.popAll(out));
	ASSERT_EQ(out.size(), 5u);
	for (int i = 0; i < 5; ++i) EXPECT_EQ(*out[i], i);
}

TEST(Channel, FailWakesBlockedProducerAndConsumer)
{
	Channel<int> full(1);
	full.push(1);
	std::atomic<int> producer_result{-1};
	std::thread producer([&] { producer_result = int(full.push(2)); });  // waits: full
	Channel<int> empty(1);
	std::atomic<int> consumer_result{-1};
	std::thread consumer(
	    [&]
	    {
		    int v;
		    consumer_result = empty.pop(v);  // waits: empty
	    });
	std::this_thread::sleep_for(50ms);
	EXPECT_EQ(producer_result.load(), -1);  // both still waiting
	EXPECT_EQ(consumer_result.load(), -1);
	const auto e = std::make_exception_ptr(std::runtime_error("disk full"));
	full.fail(e);
	empty.cancel();
	producer.join();
	consumer.join();
	EXPECT_EQ(producer_result.load(), int(Channel<int>::Push::Closed));
	EXPECT_EQ(consumer_result.load(), 0);
	EXPECT_EQ(full.error(), e);
	EXPECT_EQ(full.size(), 0u);  // the queued item was dropped
	int v;
	EXPECT_FALSE(full.pop(v));
	EXPECT_EQ(empty.error(), nullptr);  // cancelled, not failed
}

TEST(ChannelWorker, HandlesEveryItemInOrderThenFinishes)
{
	std::vector<int> seen;
	ChannelWorker<int> w("test-worker", 4, WhenFull::Wait, [&](int& v) { seen.push_back(v); });
	for (int i = 0; i < 1000; ++i) ASSERT_EQ(w.push(int(i)), ChannelWorker<int>::Push::Ok);
	w.finish();
	ASSERT_EQ(seen.size(), 1000u);  // read after finish(): joined
	for (int i = 0; i < 1000; ++i) EXPECT_EQ(seen[i], i);
}

TEST(ChannelWorker, AWorkerThatThrowsStopsAndFinishRethrows)
{
	std::atomic<int> handled{0};
	ChannelWorker<int> w("test-throw", 2, WhenFull::Wait,
	                     [&](int& v)
	                     {
		                     if (v == 5) throw std::runtime_error("cannot write item 5");
		                     ++handled;
	                     });
	// The producer never blocks forever on a worker that is gone: its pushes are refused.
	int refused = 0;
	for (int i = 0; i < 200; ++i)
		if (w.push(int(i)) == ChannelWorker<int>::Push::Closed) ++refused;
	EXPECT_GT(refused, 0);
	try
	{
		w.finish();
		FAIL() << "finish() did not rethrow";
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_STREQ(e.what(), "cannot write item 5");
	}
	EXPECT_EQ(handled.load(), 5);  // 0..4, nothing after the failure
}

TEST(ChannelWorker, AnythingThrownIsCaughtNotOnlyStdExceptions)
{
	ChannelWorker<int> w("test-any", 0, WhenFull::Wait, [](int&) { throw 42; });
	w.push(1);
	EXPECT_THROW(w.finish(), int);
}

TEST(ChannelWorker, ShutdownUnderLoadNeitherHangsNorLoses)
{
	// A slow worker, a full channel, a producer blocked in push(): destroying the worker
	// cancels, wakes the producer and joins.
	std::atomic<int> handled{0};
	std::atomic<bool> producer_done{false};
	std::atomic<int> pushed{0};
	auto w = std::make_unique<ChannelWorker<int>>("test-slow", 2, WhenFull::Wait,
	                                              [&](int&)
	                                              {
		                                              std::this_thread::sleep_for(1ms);
		                                              ++handled;
	                                              });
	std::thread producer(
	    [&]
	    {
		    for (int i = 0; i < 100000; ++i)
		    {
			    if (w->push(int(i)) != ChannelWorker<int>::Push::Ok) break;
			    ++pushed;
		    }
		    producer_done = true;
	    });
	std::this_thread::sleep_for(30ms);
	w->channel().cancel();  // what the destructor does first, while the producer is blocked
	producer.join();
	EXPECT_TRUE(producer_done.load());
	w.reset();  // joins the worker
	EXPECT_LT(pushed.load(), 100000);
	EXPECT_LE(handled.load(), pushed.load());
	EXPECT_GE(handled.load(), pushed.load() - 3);  // at most the queue and the item in hand lost
}

TEST(ChannelWorker, DropPolicyCountsWhatTheWorkerCouldNotTake)
{
	std::atomic<bool> release{false};
	std::atomic<int> handled{0};
	ChannelWorker<int> w("test-drop", 3, WhenFull::Drop,
	                     [&](int&)
	                     {
		                     while (!release) std::this_thread::sleep_for(1ms);
		                     ++handled;
	                     });
	int ok = 0;
	for (int i = 0; i < 50; ++i) ok += w.push(int(i)) == ChannelWorker<int>::Push::Ok;
	release = true;
	w.finish();
	EXPECT_EQ(std::size_t(ok) + w.dropped(), 50u);
	EXPECT_EQ(handled.load(), ok);
	EXPECT_LE(ok, 4);  // the channel's 3 and the one the worker holds
	EXPECT_GE(ok, 3);
}
