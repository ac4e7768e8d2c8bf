#include <skidloc/io/errors.h>
#include <skidloc/io/stderr_capture.h>
#include <skidloc/io/yaml_text.h>

#include <cstdio>
#include <iostream>
#include <regex>
#include <set>
#include <vector>

namespace skidloc::io
{
namespace
{
[[noreturn]] void failAt(const std::string& file, std::size_t line, const std::string& what)
{
	throw ConfigError(file + ":" + std::to_string(line) + ": " + what);
}

/** The key of a block-map line `KEY: ...` starting at `pos`, and where its value starts. */
bool blockKey(const std::string& l, std::size_t pos, std::string& key, std::size_t& value)
{
	if (pos >= l.size()) return false;
	if (l[pos] == '"' || l[pos] == '\'')
	{
		const auto close = l.find(l[pos], pos + 1);
		if (close == std::string::npos || close + 1 >= l.size() || l[close + 1] != ':')
			return false;
		key = l.substr(pos + 1, close - pos - 1);
		value = close + 2;
		return value >= l.size() || l[value] == ' ';
	}
	if (std::string("{[|>&*!%@`#").find(l[pos]) != std::string::npos) return false;
	for (std::size_t i = pos; i < l.size(); ++i)
	{
		if (l[i] == '#' && l[i - 1] == ' ') return false;
		if (l[i] == ':' && (i + 1 == l.size() || l[i + 1] == ' '))
		{
			key = l.substr(pos, i - pos);
			while (!key.empty() && key.back() == ' ') key.pop_back();
			value = i + 1;
			return true;
		}
	}
	return false;
}

/** Net opening of flow collections ([ {) in a value, outside quotes and comments. */
int flowDepthChange(const std::string& v)
{
	int d = 0;
	char quote = 0;
	for (std::size_t i = 0; i < v.size(); ++i)
	{
		const char c = v[i];
		if (quote)
		{
			if (c == quote) quote = 0;
			continue;
		}
		if (c == '#' && (i == 0 || v[i - 1] == ' ')) break;
		if ((c == '"' || c == '\'') &&
		    (i == 0 || v[i - 1] == ' ' || v[i - 1] == '[' || v[i - 1] == '{' || v[i - 1] == ','))
			quote = c;
		else if (c == '[' || c == '{')
			++d;
		else if (c == ']' || c == '}')
			--d;
	}
	return d;
}
}  // namespace

namespace
{
/** The 1-based line of the first byte that is not valid UTF-8 text (control characters other
 *  than tab, CR and LF included), or 0. libfyaml loops forever on some such input. */
std::size_t badTextLine(const std::string& text)
{
	std::size_t line = 1;
	for (std::size_t i = 0; i < text.size();)
	{
		const auto c = static_cast<unsigned char>(text[i]);
		if (c == '\n') ++line;
		if (c < 0x80)
		{
			if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) return line;
			++i;
			continue;
		}
		const int n = (c & 0xe0) == 0xc0 ? 1 : (c & 0xf0) == 0xe0 ? 2 : (c & 0xf8) == 0xf0 ? 3 : -1;
		if (n < 0 || c == 0xc0 || c == 0xc1) return line;
		for (int k = 1; k <= n; ++k)
			if (i + k >= text.size() || (static_cast<unsigned char>(text[i + k]) & 0xc0) != 0x80)
				return line;
		i += n + 1;
	}
	return 0;
}
}  // namespace

void checkYamlText(const std::string& text, const std::string& file)
{
	if (const auto bad = badTextLine(text))
		failAt(file, bad, "not UTF-8 text (a binary file, or a control character)");
	struct Map
	{
		std::size_t indent;
		std::set<std::string> keys;
	};
	std::vector<Map> maps;
	long scalar_parent = -1;  // inside a block scalar (| or >) of a key at this column
	int flow = 0;             // open flow collections
	std::size_t n = 0;
	for (std::size_t b = 0; b <= text.size(); ++n)
	{
		auto e = text.find('\n', b);
		if (e == std::string::npos) e = text.size();
		std::string l = text.substr(b, e - b);
		b = e + 1;
		if (!l.empty() && l.back() == '\r') l.pop_back();
		const auto first = l.find_first_not_of(" \t");
		if (first == std::string::npos || l[first] == '#') continue;
		const std::size_t indent = l.find_first_not_of(' ');
		if (scalar_parent >= 0 && long(indent) > scalar_parent) continue;
		scalar_parent = -1;
		if (l[indent] == '\t')
			failAt(file, n + 1, "tab in the indentation (YAML indents with spaces only)");
		if (flow > 0)
		{
			flow += flowDepthChange(l);
			continue;
		}
		if (indent == 0 && l[0] == '%')  // libfyaml hangs on some malformed directives
			failAt(file, n + 1, "YAML directives (%) are not supported in skidloc configs");
		if (indent == 0 && (l.rfind("---", 0) == 0 || l.rfind("...", 0) == 0))
		{
			maps.clear();
			continue;
		}
		std::size_t pos = indent;
		bool item = false;
		while (pos < l.size() && l[pos] == '-' && (pos + 1 == l.size() || l[pos + 1] == ' '))
		{
			item = true;
			pos = l.find_first_not_of(' ', pos + 1);
			if (pos == std::string::npos) pos = l.size();
		}
		std::string key;
		std::size_t value = pos;
		if (blockKey(l, pos, key, value))
		{
			while (!maps.empty() &&
			       (maps.back().indent > pos || (item && maps.back().indent == pos)))
				maps.pop_back();
			if (!maps.empty() && maps.back().indent == pos)
			{
				if (!maps.back().keys.insert(key).second)
					failAt(file, n + 1, "duplicate key '" + key + "'");
			}
			else
				maps.push_back({pos, {key}});
		}
		const auto v = l.find_first_not_of(' ', value);
		if (v == std::string::npos) continue;
		if (l[v] == '|' || l[v] == '>')
			scalar_parent = long(pos);
		else
			flow += flowDepthChange(l.substr(v));
	}
}

mrpt::containers::yaml parseYamlText(const std::string& text, const std::string& file)
{
	checkYamlText(text, file);
	std::string error;
	mrpt::containers::yaml doc;
	StderrCapture capture;
	try
	{
		doc = mrpt::containers::yaml::FromText(text);
	}
	catch (const std::exception& e)
	{
		error = oneLine(e);
	}
	const std::string said = capture.text();
	// libfyaml: "<memory-@0x...>:LINE:COLUMN: error: WHAT", then the line and a marker.
	static const std::regex kDiag(R"(>:(\d+):(\d+): (error|warning): ([^\n]*))");
	std::smatch m;
	if (std::regex_search(said, m, kDiag))
		failAt(file, std::stoul(m[1].str()), "invalid YAML: " + oneLine(m[4].str()));
	if (!said.empty()) std::cerr << said;  // not the parser's: pass it on
	if (!error.empty()) throw ConfigError(file + ": invalid YAML (" + error + ")");
	return doc;
}
}  // namespace skidloc::io
