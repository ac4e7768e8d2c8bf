#include <skidloc/io/number_format.h>

#include <charconv>
#include <cmath>

namespace skidloc::io
{
namespace
{
void append(std::string& out, double v, std::chars_format f, int precision)
{
	if (std::isnan(v)) return out.append("nan"), void();
	if (std::isinf(v)) return out.append(v > 0 ? "inf" : "-inf"), void();
	char buf[64];
	const auto r = std::to_chars(buf, buf + sizeof(buf), v, f, precision);
	out.append(buf, r.ptr);
}
}  // namespace

void appendFixed(std::string& out, double v, int precision)
{
	// Fast path: scale to an integer and print that (the common case for poses, speeds and
	// slips); to_chars' general fixed formatting is several times slower.
	static constexpr double kPow10[] = {1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
	if (precision >= 0 && precision <= 9 && std::abs(v) < 1e17 / kPow10[precision])
	{
		const double scaled = std::round(std::abs(v) * kPow10[precision]);
		auto n = static_cast<unsigned long long>(scaled);
		char digits[32];
		const auto r = std::to_chars(digits, digits + sizeof(digits), n);
		std::size_t len = r.ptr - digits;
		if (v < 0 && n != 0) out += '-';
		const std::size_t p = static_cast<std::size_t>(precision);
		if (len <= p)
		{
			out += '0';
			if (p) out += '.';
			out.append(p - len, '0');
			out.append(digits, len);
		}
		else
		{
			out.append(digits, len - p);
			if (p) out += '.', out.append(digits + len - p, p);
		}
		return;
	}
	append(out, v, std::chars_format::fixed, precision);
}

void appendScientific(std::string& out, double v, int precision)
{
	// std::to_chars is correctly rounded and, for this format, faster than scaling by
	// log10/pow first (54 vs 97 ns per number, docs/results.md).
	append(out, v, std::chars_format::scientific, precision);
}
}  // namespace skidloc::io
