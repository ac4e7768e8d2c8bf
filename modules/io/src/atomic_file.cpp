#include <skidloc/io/atomic_file.h>

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace skidloc::io
{
AtomicFile::AtomicFile(std::string path, bool binary)
	: path_(std::move(path)), tmp_(path_ + ".tmp-" + std::to_string(::getpid()))
{
	out_.open(tmp_, binary ? std::ios::out | std::ios::binary | std::ios::trunc
						   : std::ios::out | std::ios::trunc);
	if (!out_)
		throw std::runtime_error(
			"cannot write '" + path_ + "': " + std::strerror(errno));
}

AtomicFile::~AtomicFile()
{
	if (!committed_)
	{
		out_.close();
		std::remove(tmp_.c_str());
	}
}

void AtomicFile::commit()
{
	if (committed_) return;
	out_.flush();
	out_.close();
	if (out_.fail()) throw std::runtime_error("error writing '" + path_ + "'");
	if (std::rename(tmp_.c_str(), path_.c_str()) != 0)
		throw std::runtime_error(
			"cannot rename '" + tmp_ + "' to '" + path_ + "': " + std::strerror(errno));
	committed_ = true;
}

void writeFileAtomically(const std::string& path, const std::string& text)
{
	AtomicFile f(path);
	f.stream() << text;
	f.commit();
}

}  // namespace skidloc::io
