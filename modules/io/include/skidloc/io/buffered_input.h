#pragma once
// A read buffer in front of another mrpt::io::CStream. MRPT deserialises an object as many
// small reads (one per field); from CFileGZInputStream each is a gzread() call. This serves
// them from a block read at once (docs/results.md, "Replay speed").
//
// It can also copy out the bytes it hands out (a tap): the reader of a rawlog uses this to keep
// each object's serialised form, which estimates.rawlog repeats, instead of serialising the
// object again. The copy is made in blocks (at a refill and when the tap stops), not per read.

#include <mrpt/io/CStream.h>

#include <cstring>
#include <stdexcept>
#include <vector>

namespace skidloc::io
{
class BufferedInput : public mrpt::io::CStream
{
public:
	explicit BufferedInput(mrpt::io::CStream& in, std::size_t block = 1 << 16)
	    : in_(in), buf_(block)
	{
	}

	size_t Read(void* out, size_t n) override
	{
		auto* dst = static_cast<char*>(out);
		size_t done = 0;
		while (done < n)
		{
			if (pos_ == end_)
			{
				flushTap();
				if (n - done >= buf_.size())  // a large read: straight through
				{
					const size_t r = in_.Read(dst + done, n - done);
					if (tap_) tap_->insert(tap_->end(), dst + done, dst + done + r);
					consumed_ += r;
					return done + r;
				}
				pos_ = tap_from_ = 0;
				end_ = in_.Read(buf_.data(), buf_.size());
				if (end_ == 0) break;  // end of the stream
			}
			const size_t k = std::min(n - done, end_ - pos_);
			std::memcpy(dst + done, buf_.data() + pos_, k);
			pos_ += k, done += k, consumed_ += k;
		}
		return done;
	}
	size_t Write(const void*, size_t) override
	{
		throw std::logic_error("BufferedInput is read-only");
	}
	uint64_t Seek(int64_t, TSeekOrigin) override
	{
		throw std::logic_error("BufferedInput cannot seek");
	}
	/** From now on, every byte handed out is also appended to `out` (until stopTap()). */
	void startTap(std::vector<char>& out)
	{
		tap_ = &out;
		tap_from_ = pos_;
	}
	/** Completes `out` with the bytes handed out since startTap() and stops copying. */
	void stopTap()
	{
		flushTap();
		tap_ = nullptr;
	}

	/** Bytes handed out so far (not what was read ahead from `in`). */
	uint64_t getPosition() const override { return consumed_; }
	uint64_t getTotalBytesCount() const override { return in_.getTotalBytesCount(); }

private:
	mrpt::io::CStream& in_;
	std::vector<char> buf_;
	size_t pos_ = 0, end_ = 0;
	uint64_t consumed_ = 0;
	std::vector<char>* tap_ = nullptr;
	size_t tap_from_ = 0;  ///< buf_[tap_from_, pos_) is handed out but not yet in *tap_

	void flushTap()
	{
		if (tap_) tap_->insert(tap_->end(), buf_.data() + tap_from_, buf_.data() + pos_);
		tap_from_ = pos_;
	}
};
}  // namespace skidloc::io
