#pragma once
// An mrpt::io::CStream that appends whatever is written to a byte buffer. MRPT serialises an
// object as many small writes (one per field); into a file stream each costs a std::ostream
// call, into this a memcpy. The owner writes bytes() out in large blocks and clears it.

#include <mrpt/io/CStream.h>

#include <stdexcept>
#include <string>

namespace skidloc::io
{
class ByteSink : public mrpt::io::CStream
{
public:
	size_t Write(const void* data, size_t n) override
	{
		bytes_.append(static_cast<const char*>(data), n);
		return n;
	}
	size_t Read(void*, size_t) override { throw std::logic_error("ByteSink is write-only"); }
	uint64_t Seek(int64_t, TSeekOrigin) override { throw std::logic_error("ByteSink cannot seek"); }
	uint64_t getTotalBytesCount() const override { return bytes_.size(); }
	uint64_t getPosition() const override { return bytes_.size(); }

	const std::string& bytes() const { return bytes_; }
	/** Empties the buffer, keeping its memory for the next block. */
	void clear() { bytes_.clear(); }

private:
	std::string bytes_;
};
}  // namespace skidloc::io
