#include <skidloc/io/number_format.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace skidloc::io
{
namespace
{
// Exact powers of ten (all up to 1e22 are representable doubles).
constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr std::uint64_t kPow10u[] = {
    1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000, 1000000000, 10000000000ULL};

char* put(char* out, const char* text)
{
	const std::size_t n = std::strlen(text);
	std::memcpy(out, text, n);
	return out + n;
}

/** std::to_chars, with "nan" and "inf" as the fast paths write them. */
char* general(char* out, double v, std::chars_format f, int precision)
{
	if (std::isnan(v)) return put(out, "nan");
	if (std::isinf(v)) return put(out, v > 0 ? "inf" : "-inf");
	return std::to_chars(out, out + kMaxNumberChars, v, f, precision).ptr;
}

/** Writes the `n` lowest decimal digits of `f` (zero-padded) ending at `end`. */
void digitsBackwards(char* end, std::uint64_t f, std::size_t n)
{
	static constexpr char kPairs[] =
	    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
	    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
	    "8081828384858687888990919293949596979899";
	for (; n >= 2; n -= 2, f /= 100)
	{
		const auto* p = kPairs + 2 * (f % 100);
		*--end = p[1];
		*--end = p[0];
	}
	if (n) *--end = static_cast<char>('0' + f % 10);
}

/** n / 10^p, a point and the p digits of n % 10^p (n = 123456, p = 4: "12.3456"). */
char* writeScaled(char* out, std::uint64_t n, std::size_t p)
{
	const std::uint64_t ip = n / kPow10u[p];
	out = std::to_chars(out, out + kMaxNumberChars, ip).ptr;
	if (p)
	{
		*out++ = '.';
		out += p;
		digitsBackwards(out, n - ip * kPow10u[p], p);
	}
	return out;
}
}  // namespace

char* writeFixed(char* out, double v, int precision)
{
	// Fast path: scale to an integer, print its integer part and its `precision` fraction
	// digits (the common case for poses, speeds and slips); to_chars' general fixed
	// formatting is slower (docs/results.md, "Replay speed").
	const double a = std::abs(v);
	if (precision >= 0 && precision <= 9 && a < 1e17 / kPow10[precision])
	{
		// Rounds half away from zero, as std::round, without a libm call per number.
		const auto n = static_cast<std::uint64_t>(a * kPow10[precision] + 0.5);
		const auto p = static_cast<std::size_t>(precision);
		if (v < 0 && n != 0) *out++ = '-';
		return writeScaled(out, n, p);
	}
	return general(out, v, std::chars_format::fixed, precision);
}

char* writeScientific(char* out, double v, int precision)
{
	// Fast path for decimal exponents within ±21: the mantissa by one multiplication or
	// division by an exact power of ten, then as writeFixed does. Elsewhere std::to_chars.
	const double a = std::abs(v);
	if (std::isfinite(v) && a != 0 && precision >= 0 && precision <= 9)
	{
		// The binary exponent from the bits (a is finite and non-zero; subnormals, exponent
		// field 0, have decimal exponents far outside ±21 and go to to_chars below), then
		// floor(k log10 2) = (k · 78913) >> 18 for |k| < 1,000: e or e − 1.
		std::uint64_t bits;
		std::memcpy(&bits, &a, sizeof bits);
		const int k = static_cast<int>((bits >> 52) & 0x7ff) - 1023;  // a ∈ [2^k, 2^(k+1))
		int e = (k * 78913) >> 18;
		if (k == -1023) e = -400;
		if (e >= -21 && e <= 21)
		{
			if ((e + 1 >= 0 ? a >= kPow10[e + 1] : a * kPow10[-(e + 1)] >= 1.0)) ++e;
			const double m = e >= 0 ? a / kPow10[e] : a * kPow10[-e];  // [1, 10)
			const auto p = static_cast<std::size_t>(precision);
			auto n = static_cast<std::uint64_t>(m * kPow10[p] + 0.5);
			if (n >= kPow10u[p + 1]) n /= 10, ++e;  // 9.99995 → 1.0000e+01
			if (v < 0) *out++ = '-';
			char* end = writeScaled(out, n, p);  // one leading digit
			*end++ = 'e';
			*end++ = e < 0 ? '-' : '+';
			end += 2;
			digitsBackwards(end, static_cast<std::uint64_t>(std::abs(e)), 2);
			return end;
		}
	}
	return general(out, v, std::chars_format::scientific, precision);
}

void appendFixed(std::string& out, double v, int precision)
{
	char buf[kMaxNumberChars];
	out.append(buf, static_cast<std::size_t>(writeFixed(buf, v, precision) - buf));
}

void appendScientific(std::string& out, double v, int precision)
{
	char buf[kMaxNumberChars];
	out.append(buf, static_cast<std::size_t>(writeScientific(buf, v, precision) - buf));
}
}  // namespace skidloc::io
