#include <skidloc/io/channel.h>

#include <pthread.h>

namespace skidloc::io
{
void WorkerThread::start(std::string name, std::function<void()> body)
{
	join();
	error_ = nullptr;
	thread_ = std::thread(
	    [this, name = std::move(name), body = std::move(body)]
	    {
		    pthread_setname_np(pthread_self(), name.substr(0, 15).c_str());  // top -H, perf, gdb
		    try
		    {
			    body();
		    }
		    catch (...)
		    {
			    error_ = std::current_exception();  // read by join(), after the thread ends
		    }
	    });
}

std::exception_ptr WorkerThread::join()
{
	if (thread_.joinable()) thread_.join();
	return error_;
}
}  // namespace skidloc::io
