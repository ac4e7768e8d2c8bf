#include <skidloc/io/errors.h>
#include <skidloc/io/gzip_input.h>
#include <skidloc/io/input_file.h>

#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace skidloc::io
{
struct GzipInput::Zlib
{
	z_stream s{};
};

GzipInput::GzipInput(const std::string& path) : path_(path), in_(1 << 18)
{
	requireRegularFile(path, "rawlog file");
	std::error_code ec;
	file_size_ = std::filesystem::file_size(path, ec);
	f_ = std::fopen(path.c_str(), "rb");
	if (!f_) throw InputError(path + ": cannot open rawlog: " + std::strerror(errno));
	z_ = std::make_unique<Zlib>();
	refill();
	gzip_ = z_->s.avail_in >= 2 && z_->s.next_in[0] == 0x1f && z_->s.next_in[1] == 0x8b;
	if (!gzip_ && z_->s.avail_in == 1 && z_->s.next_in[0] == 0x1f)
		throw TruncatedInput(path + ": truncated gzip stream: the file ends after 1 byte");
	if (gzip_ && inflateInit2(&z_->s, 15 + 16) != Z_OK)
		throw InputError(path + ": cannot initialise zlib");
}

GzipInput::~GzipInput()
{
	if (gzip_) inflateEnd(&z_->s);
	if (f_) std::fclose(f_);
}

bool GzipInput::refill()
{
	if (eof_) return false;
	const size_t r = std::fread(in_.data(), 1, in_.size(), f_);
	if (r < in_.size())
	{
		if (std::ferror(f_)) throw InputError(path_ + ": error reading rawlog");
		eof_ = true;
	}
	z_->s.next_in = in_.data();
	z_->s.avail_in = static_cast<uInt>(r);
	return r > 0;
}

size_t GzipInput::inflateInto(unsigned char* out, size_t n)
{
	auto& s = z_->s;
	s.next_out = out;
	s.avail_out = static_cast<uInt>(std::min<size_t>(n, 1u << 30));
	while (s.avail_out > 0 && !done_)
	{
		if (s.avail_in == 0 && !refill())
			throw TruncatedInput(path_ + ": truncated gzip stream: the file ends after " +
			                     std::to_string(produced_ + (s.next_out - out)) +
			                     " decompressed bytes, before the stream's end (its CRC-32 and "
			                     "length)");
		const uInt before = s.avail_in;
		const int rc = inflate(&s, Z_NO_FLUSH);
		consumed_ += before - s.avail_in;
		if (rc == Z_STREAM_END)
		{
			// Another member may follow (concatenated gzip files are one stream).
			if (s.avail_in == 0) refill();
			if (s.avail_in == 0)
				done_ = true;
			else if (s.avail_in >= 2 && s.next_in[0] == 0x1f && s.next_in[1] == 0x8b)
				inflateReset(&s);
			else
				throw InputError(path_ + ": corrupt gzip file: data after the end of the stream");
		}
		else if (rc != Z_OK && rc != Z_BUF_ERROR)
			throw InputError(path_ + ": corrupt gzip stream after " +
			                 std::to_string(produced_ + (s.next_out - out)) +
			                 " decompressed bytes: " + (s.msg ? s.msg : "zlib error"));
	}
	const size_t got = static_cast<size_t>(s.next_out - out);
	produced_ += got;
	return got;
}

size_t GzipInput::Read(void* out, size_t n)
{
	auto* dst = static_cast<unsigned char*>(out);
	if (gzip_)
	{
		if (!failure_.empty()) throw InputError(failure_);
		try
		{
			return inflateInto(dst, n);
		}
		catch (const TruncatedInput& e)
		{
			truncated_ = true;
			failure_ = e.what();
			throw;
		}
		catch (const std::exception& e)
		{
			failure_ = e.what();
			throw;
		}
	}
	size_t done = 0;
	auto& s = z_->s;
	while (done < n && (s.avail_in > 0 || refill()))
	{
		const size_t k = std::min<size_t>(n - done, s.avail_in);
		std::memcpy(dst + done, s.next_in, k);
		s.next_in += k, s.avail_in -= static_cast<uInt>(k), done += k, consumed_ += k;
	}
	return done;
}

size_t GzipInput::Write(const void*, size_t)
{
	throw std::logic_error("GzipInput is read-only");
}
uint64_t GzipInput::Seek(int64_t, TSeekOrigin)
{
	throw std::logic_error("GzipInput cannot seek");
}
}  // namespace skidloc::io
