#pragma once
// A file read as an mrpt::io::CStream, gzip-compressed (one or more members, detected by the
// magic number) or plain. Unlike mrpt::io::CFileGZInputStream it checks the end of a gzip
// stream: a file that ends before the stream's trailer (CRC-32 and length) is truncated, and
// a wrong trailer is corrupt, where gzread() would report a clean end of the data.

#include <mrpt/io/CStream.h>

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace skidloc::io
{
class GzipInput : public mrpt::io::CStream
{
public:
	/** Opens a regular file; throws InputError naming it. */
	explicit GzipInput(const std::string& path);
	~GzipInput() override;
	GzipInput(const GzipInput&) = delete;
	GzipInput& operator=(const GzipInput&) = delete;

	/** Returns 0 only at the complete end of the data. Throws TruncatedInput when the file
	 *  ends inside a gzip stream, InputError when the stream is corrupt. */
	size_t Read(void* out, size_t n) override;
	size_t Write(const void*, size_t) override;
	uint64_t Seek(int64_t, TSeekOrigin) override;
	/** The file's size and the bytes of it consumed (compressed, for .gz). */
	uint64_t getTotalBytesCount() const override { return file_size_; }
	uint64_t getPosition() const override { return consumed_; }
	bool compressed() const { return gzip_; }
	/** The error Read() threw last, if any ("" otherwise), and whether it was the file
	 *  ending early: MRPT rewords exceptions thrown inside an object's deserialisation. */
	const std::string& failure() const { return failure_; }
	bool truncated() const { return truncated_; }
	/** True once the data ended where the (last) gzip stream ended, or for a plain file. */
	bool complete() const { return !gzip_ || done_; }

private:
	struct Zlib;
	std::string path_;
	std::FILE* f_ = nullptr;
	std::unique_ptr<Zlib> z_;
	std::vector<unsigned char> in_;
	bool gzip_ = false, eof_ = false, done_ = false, truncated_ = false;
	std::string failure_;
	uint64_t file_size_ = 0, consumed_ = 0, produced_ = 0;

	bool refill();
	size_t inflateInto(unsigned char* out, size_t n);
};
}  // namespace skidloc::io
