#pragma once
// Error types that carry a one-line, user-facing message.

#include <stdexcept>
#include <string>

namespace skidloc::io
{
/** A configuration file is unreadable or invalid. Message: "FILE: key 'a.b': what". */
class ConfigError : public std::runtime_error
{
public:
	using std::runtime_error::runtime_error;
};

/** Input data (a rawlog) cannot be read. */
class InputError : public std::runtime_error
{
public:
	using std::runtime_error::runtime_error;
};

/** An output file cannot be written or renamed. Message: "cannot write 'FILE': why". */
class OutputError : public std::runtime_error
{
public:
	using std::runtime_error::runtime_error;
};

/** A file ends before its data does (a gzip stream without its end, an object cut short). */
class TruncatedInput : public InputError
{
public:
	using InputError::InputError;
};

/** Condenses an exception message to one line. MRPT exceptions carry a header, the
 *  throwing source location and a call-stack backtrace; only the innermost "Message:" text
 *  is kept. */
std::string oneLine(const std::exception& e);
std::string oneLine(const std::string& what);

}  // namespace skidloc::io
