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
	// Fast path: scale to an integer, print its integer part and its `precision` fraction
	// digits (the common case for poses, speeds and slips); to_chars' general fixed
	// formatting is slower (docs/results.md, "Replay speed").
	static constexpr double kPow10[] = {1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
	static constexpr unsigned long long kPow10u[] = {
	    1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000, 1000000000};
	const double a = std::abs(v);
	if (precision >= 0 && precision <= 9 && a < 1e17 / kPow10[precision])
	{
		// Rounds half away from zero, as std::round, without a libm call per number.
		const auto n = static_cast<unsigned long long>(a * kPow10[precision] + 0.5);
		if (v < 0 && n != 0) out += '-';
		const auto p = static_cast<std::size_t>(precision);
		char buf[32];
		auto* end = std::to_chars(buf, buf + sizeof(buf), n / kPow10u[p]).ptr;
		if (p)
		{
			*end++ = '.';
			unsigned long long f = n % kPow10u[p];
			for (std::size_t i = p; i-- > 0; f /= 10) end[i] = static_cast<char>('0' + f % 10);
			end += p;
		}
		out.append(buf, end);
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
