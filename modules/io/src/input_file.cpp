#include <skidloc/io/errors.h>
#include <skidloc/io/input_file.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace skidloc::io
{
void requireRegularFile(const std::string& path, const std::string& what)
{
	namespace fs = std::filesystem;
	std::error_code ec;
	const auto st = fs::status(path, ec);
	if (path.empty()) throw InputError("empty file name given for the " + what);
	if (st.type() == fs::file_type::not_found) throw InputError(path + ": " + what + " not found");
	if (ec) throw InputError(path + ": cannot access the " + what + ": " + ec.message());
	const char* kind = st.type() == fs::file_type::directory ? "a folder"
	                   : st.type() == fs::file_type::fifo    ? "a FIFO (pipe)"
	                   : st.type() == fs::file_type::character || st.type() == fs::file_type::block
	                       ? "a device"
	                   : st.type() == fs::file_type::socket ? "a socket"
	                                                        : nullptr;
	if (kind) throw InputError(path + ": is " + std::string(kind) + ", not a regular " + what);
	if (st.type() != fs::file_type::regular) throw InputError(path + ": not a regular " + what);
}

std::string readWholeFile(const std::string& path, const std::string& what,
                          std::uintmax_t max_bytes)
{
	requireRegularFile(path, what);
	std::error_code ec;
	const auto size = std::filesystem::file_size(path, ec);
	if (!ec && size > max_bytes)
		throw InputError(path + ": " + what + " of " + std::to_string(size) +
		                 " bytes, more than the " + std::to_string(max_bytes) + " allowed");
	std::ifstream f(path, std::ios::binary);
	if (!f) throw InputError(path + ": cannot open the " + what + ": " + std::strerror(errno));
	std::string text(static_cast<std::size_t>(ec ? 0 : size), '\0');
	f.read(text.data(), static_cast<std::streamsize>(text.size()));
	text.resize(static_cast<std::size_t>(f.gcount()));
	if (f.bad()) throw InputError(path + ": error reading the " + what);
	return text;
}
}  // namespace skidloc::io
