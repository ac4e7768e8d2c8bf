#include <skidloc/io/errors.h>

#include <sstream>

namespace skidloc::io
{
std::string oneLine(const std::string& what)
{
	// MRPT: "==== MRPT exception ====\nMessage:  TEXT\nLocation: ...\nCall stack backtrace:..."
	std::istringstream ss(what);
	std::string line, message, first;
	while (std::getline(ss, line))
	{
		// An MRPT exception with an empty message is no message: not "Message:" itself.
		if (first.empty() && !line.empty() && line.rfind("====", 0) != 0 &&
		    line.rfind("Message:", 0) != 0)
			first = line;
		const auto p = line.find("Message:");
		if (p != std::string::npos)
		{
			message = line.substr(p + 8);
			const auto b = message.find_first_not_of(" \t");
			message = b == std::string::npos ? std::string() : message.substr(b);
		}
	}
	std::string out = !message.empty() ? message : first;
	while (!out.empty() && (out.back() == ' ' || out.back() == '\r')) out.pop_back();
	// Corrupt input can put arbitrary bytes into a message (e.g. a garbled class name):
	// keep the line printable and valid UTF-8 for summary.json.
	for (char& c : out)
		if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
	return out.empty() ? std::string("unknown error") : out;
}

std::string oneLine(const std::exception& e)
{
	return oneLine(std::string(e.what()));
}

}  // namespace skidloc::io
