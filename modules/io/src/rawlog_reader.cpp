#include <skidloc/io/allocation_budget.h>
#include <skidloc/io/rawlog_reader.h>

namespace skidloc::io
{
RawlogReader::RawlogReader(const std::string& file, std::size_t max_object_bytes)
    : file_(file), max_object_bytes_(max_object_bytes)
{
	file_in_ = std::make_unique<GzipInput>(file_);  // requires a regular file
	file_size_ = file_in_->getTotalBytesCount();
	if (file_size_ == 0) throw InputError(file_ + ": rawlog file is empty");
	in_ = std::make_unique<BufferedInput>(*file_in_);
	archive_ = std::make_unique<mrpt::serialization::CArchiveStreamBase<BufferedInput>>(*in_);
}

void RawlogReader::throwTruncated(const std::string& why) const
{
	throw TruncatedInput(
	    file_ + ": truncated rawlog: " +
	    (why.empty() ? "object #" + std::to_string(index_) + " ends before its data is complete"
	                 : why) +
	    " (" + std::to_string(index_) + " complete objects were read)");
}

mrpt::serialization::CSerializable::Ptr RawlogReader::next(std::vector<char>& raw)
{
	in_->startTap(raw);
	try
	{
		auto obj = next();
		in_->stopTap();
		return obj;
	}
	catch (...)
	{
		in_->stopTap();
		throw;
	}
}

mrpt::serialization::CSerializable::Ptr RawlogReader::next()
{
	const std::uint64_t pos_before = in_->getPosition();
	AllocationBudget budget(max_object_bytes_);
	const auto tooLarge = [&]
	{
		return InputError(file_ + ": object #" + std::to_string(index_) + " needs more than " +
		                  std::to_string(max_object_bytes_ >> 20) +
		                  " MB of memory to be read (--max-object-mb): a corrupt length field, "
		                  "or raise the limit");
	};
	// The gzip stream's own error, whatever MRPT made of it.
	const auto streamFailure = [&]
	{
		const std::string& msg = file_in_->failure();
		if (msg.empty()) return;
		if (file_in_->truncated())
			throwTruncated(msg.substr(std::min(msg.size(), file_.size() + 2)));
		throw InputError(msg);
	};
	try
	{
		auto obj = archive_->ReadObject();
		++index_;
		return obj;
	}
	catch (const mrpt::serialization::CExceptionEOF&)
	{
		if (budget.exceeded()) throw tooLarge();
		streamFailure();
		if (!file_in_->complete()) throwTruncated("the gzip stream ends without its trailer");
		if (in_->getPosition() == pos_before) return nullptr;  // clean end between objects
		throwTruncated();
	}
	catch (const std::exception& e)
	{
		if (budget.exceeded()) throw tooLarge();
		streamFailure();
		const std::string msg = oneLine(e);
		// Objects cut short inside nested reads surface as "(EOF?) Cannot read requested
		// number of bytes" rather than as CExceptionEOF.
		if (msg.find("EOF") != std::string::npos) throwTruncated();
		// mrpt-rtti/serialization words it "...class 'NAME' which is not registered".
		if (msg.find("not registered") != std::string::npos ||
		    msg.find("Unknown class") != std::string::npos)
			throw InputError(file_ + ": object #" + std::to_string(index_) + ": " + msg +
			                 " (load the library that defines it with --plugins LIB.so)");
		throw InputError(file_ + ": corrupt rawlog at object #" + std::to_string(index_) + ": " +
		                 msg);
	}
}

}  // namespace skidloc::io
