#include <skidloc/io/atomic_file.h>
#include <skidloc/io/errors.h>

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace skidloc::io
{
AtomicPath::AtomicPath(std::string path)
    : path_(std::move(path)), tmp_(path_ + ".tmp-" + std::to_string(::getpid()))
{
}

AtomicPath::~AtomicPath()
{
	if (!committed_) std::remove(tmp_.c_str());
}

void AtomicPath::commit()
{
	if (committed_) return;
	if (std::rename(tmp_.c_str(), path_.c_str()) != 0)
		throw OutputError("cannot rename '" + tmp_ + "' to '" + path_ +
		                  "': " + std::strerror(errno));
	committed_ = true;
}

AtomicFile::AtomicFile(std::string path, bool binary, std::size_t buffer_bytes)
    : target_(std::move(path))
{
	if (buffer_bytes > kDefaultBuffer)
	{
		// libstdc++ uses a buffer given before open(); its own is kDefaultBuffer bytes.
		buffer_.reset(new char[buffer_bytes]);  // not value-initialised: nothing to zero
		out_.rdbuf()->pubsetbuf(buffer_.get(), static_cast<std::streamsize>(buffer_bytes));
	}
	out_.open(tempPath(), binary ? std::ios::out | std::ios::binary | std::ios::trunc
	                             : std::ios::out | std::ios::trunc);
	if (!out_) throw OutputError("cannot write '" + this->path() + "': " + std::strerror(errno));
}

AtomicFile::~AtomicFile()
{
	if (out_.is_open()) out_.close();  // before ~AtomicPath removes the temporary
}

void AtomicFile::close()
{
	if (!out_.is_open()) return;
	out_.flush();
	out_.close();
	if (out_.fail()) throw OutputError("error writing '" + path() + "'");
}

void AtomicFile::commit()
{
	close();
	target_.commit();
}

void writeFileAtomically(const std::string& path, const std::string& text)
{
	AtomicFile f(path);
	f.stream() << text;
	f.commit();
}

}  // namespace skidloc::io
