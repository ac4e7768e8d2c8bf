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
	// Fast path: mantissa through appendFixed, exponent as an integer ("1.2345e-05").
	if (std::isfinite(v) && v != 0 && precision >= 0 && precision <= 9)
	{
		int e = static_cast<int>(std::floor(std::log10(std::abs(v))));
		double m = v / std::pow(10.0, e);
		const double lim = 10.0 - 0.5 * std::pow(10.0, -precision);
		if (std::abs(m) >= lim) m /= 10, ++e;  // rounding carried into the next decade
		if (std::abs(m) >= 1.0 - 1e-15 || e == 0)
		{
			appendFixed(out, m, precision);
			out += e < 0 ? "e-" : "e+";
			const int a = std::abs(e);
			if (a < 10) out += '0';
			char buf[8];
			const auto r = std::to_chars(buf, buf + sizeof(buf), a);
			out.append(buf, r.ptr);
			return;
		}
	}
	append(out, v, std::chars_format::scientific, precision);
}
}  // namespace skidloc::io
