#pragma once
// An mrpt::io::CStream that appends whatever is written to a byte buffer. MRPT serialises an
// object as many small writes (one per field); into a file stream each costs a std::ostream
// call, into this a memcpy. The owner writes data() out in large blocks and clears it.

#include <mrpt/io/CStream.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace skidloc::io
{
class ByteSink final : public mrpt::io::CStream
{
public:
	size_t Write(const void* data, size_t n) override
	{
		// Most writes are one field of 1 to 8 bytes: a memcpy into room already there.
		if (size_ + n > bytes_.size()) bytes_.resize(std::max(2 * bytes_.size(), size_ + n));
		std::memcpy(bytes_.data() + size_, data, n);
		size_ += n;
		return n;
	}
	size_t Read(void*, size_t) override { throw std::logic_error("ByteSink is write-only"); }
	uint64_t Seek(int64_t, TSeekOrigin) override { throw std::logic_error("ByteSink cannot seek"); }
	uint64_t getTotalBytesCount() const override { return size_; }
	uint64_t getPosition() const override { return size_; }

	const char* data() const { return bytes_.data(); }
	std::size_t size() const { return size_; }
	/** Empties the buffer, keeping its memory for the next block. */
	void clear() { size_ = 0; }

private:
	std::vector<char> bytes_;  ///< its size is the room; size_ bytes are used
	std::size_t size_ = 0;
};
}  // namespace skidloc::io
