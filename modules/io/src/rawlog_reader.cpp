#include <skidloc/io/rawlog_reader.h>

#include <filesystem>
#include <fstream>

namespace skidloc::io
{
RawlogReader::RawlogReader(const std::string& file) : file_(file)
{
	std::error_code ec;
	if (!std::filesystem::exists(file_, ec)) throw InputError(file_ + ": rawlog file not found");
	if (std::filesystem::is_directory(file_, ec))
		throw InputError(file_ + ": is a directory, not a rawlog file");
	if (!std::ifstream(file_).good())
		throw InputError(file_ + ": cannot open rawlog (permission?)");
	file_size_ = std::filesystem::file_size(file_, ec);
	if (file_size_ == 0) throw InputError(file_ + ": rawlog file is empty");

	file_in_ = std::make_unique<mrpt::io::CFileGZInputStream>();
	if (!file_in_->open(file_)) throw InputError(file_ + ": cannot open rawlog");
	in_ = std::make_unique<BufferedInput>(*file_in_);
	archive_ = std::make_unique<mrpt::serialization::CArchiveStreamBase<BufferedInput>>(*in_);
}

void RawlogReader::throwTruncated() const
{
	throw InputError(file_ + ": truncated rawlog: object #" + std::to_string(index_) +
	                 " ends before its data is complete (" + std::to_string(index_) +
	                 " complete objects were read)");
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
	try
	{
		auto obj = archive_->ReadObject();
		++index_;
		return obj;
	}
	catch (const mrpt::serialization::CExceptionEOF&)
	{
		if (in_->getPosition() == pos_before) return nullptr;  // clean end between objects
		throwTruncated();
	}
	catch (const std::exception& e)
	{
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
