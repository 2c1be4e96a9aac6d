#include "src/util/text.h"

#include <cctype>
#include <charconv>
#include <cmath>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "src/util/error.h"

namespace bench {

std::vector<std::string> splitFields(const std::string& line, bool commas) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || (commas && c == ',')) {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

bool parseDouble(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno != ERANGE;
}

void splitFieldViews(std::string_view line, bool commas, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t start = 0;
  bool in = false;
  for (std::size_t i = 0; i <= line.size(); ++i) {
    const char c = i < line.size() ? line[i] : ' ';
    const bool sep = c == ' ' || c == '\t' || c == '\r' || c == '\n' || (commas && c == ',');
    if (sep && in) out.push_back(line.substr(start, i - start));
    if (!sep && !in) start = i;
    in = !sep;
  }
}

bool parseDoubleView(std::string_view s, double& out) {
  if (s.empty()) return false;
  // from_chars takes no leading '+' (strtod does); anything else it does not take whole (hex
  // floats, out of range) goes to strtod, so both accept exactly the same text.
  const std::string_view t = s.size() > 1 && s[0] == '+' && s[1] != '+' && s[1] != '-' ? s.substr(1) : s;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), out);
  // Subnormal results: strtod reports them as out of range, so its verdict is the one.
  if (r.ec == std::errc() && r.ptr == t.data() + t.size() && std::fpclassify(out) != FP_SUBNORMAL) return true;
  return parseDouble(std::string(s), out);
}

bool parseLong(const std::string& s, long long& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtoll(s.c_str(), &end, 10);
  return end == s.c_str() + s.size() && errno != ERANGE;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

bool startsWith(const std::string& s, const std::string& p) { return s.size() >= p.size() && s.compare(0, p.size(), p) == 0; }
bool endsWith(const std::string& s, const std::string& p) { return s.size() >= p.size() && s.compare(s.size() - p.size(), p.size(), p) == 0; }

std::vector<std::pair<long, std::string>> readLines(const std::string& path, const std::string& what, bool inline_comments, bool keep_empty) {
  requireReadableFile(path, what);
  std::ifstream in(path);
  if (!in) throw fileError(path, 0, "cannot open " + what);
  std::vector<std::pair<long, std::string>> out;
  std::string line;
  long no = 0;
  while (std::getline(in, line)) {
    ++no;
    if (!line.empty() && line[0] == '#') continue;
    if (inline_comments) {
      const auto h = line.find('#');
      if (h != std::string::npos) line.resize(h);
    }
    line = trim(line);
    if (!line.empty() || keep_empty) out.emplace_back(no, line);
  }
  return out;
}

std::string fixed(double x, int decimals) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, x);
  return b;
}

std::size_t utf8Length(std::string_view s, std::size_t i) {
  // RFC 3629 / Unicode table 3-7: the lead byte says the length and the range of the second byte
  // (no overlong forms such as C0 AF, no surrogates, nothing above U+10FFFF).
  if (i >= s.size()) return 0;
  const unsigned char c = static_cast<unsigned char>(s[i]);
  if (c < 0x80) return 1;
  std::size_t len = 0;
  unsigned char lo = 0x80, hi = 0xBF;
  if (c >= 0xC2 && c <= 0xDF) {
    len = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    len = 3;
    if (c == 0xE0) lo = 0xA0;
    if (c == 0xED) hi = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    len = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + len > s.size()) return 0;
  const unsigned char second = static_cast<unsigned char>(s[i + 1]);
  if (second < lo || second > hi) return 0;
  for (std::size_t k = 2; k < len; ++k)
    if ((static_cast<unsigned char>(s[i + k]) >> 6) != 0x2) return 0;
  return len;
}

bool isUtf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t len = utf8Length(s, i);
    if (len == 0) return false;
    i += len;
  }
  return true;
}

std::string validText(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t len = utf8Length(s, i);
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (len == 0 || (len == 1 && c < 0x20 && c != '\n' && c != '\t') || c == 0x7f) {
      out += "\xEF\xBF\xBD";  // U+FFFD, the replacement character
      ++i;
      continue;
    }
    out.append(s.substr(i, len));
    i += len;
  }
  return out;
}

std::string clip(const std::string& s, std::size_t max) {
  std::string out;
  out.reserve(std::min(s.size(), max) + 32);
  std::size_t i = 0;
  while (i < s.size() && out.size() < max) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    // A well-formed UTF-8 sequence is kept whole; any other byte outside printable ASCII is '?'.
    const std::size_t len = utf8Length(s, i);
    bool ok = len > 0;
    if (len == 1) ok = (c >= 0x20 && c < 0x7f) || c == '\t';
    if (ok) {
      out.append(s, i, len);
      i += len;
    } else {
      out.push_back('?');
      ++i;
    }
  }
  if (i < s.size()) out += "... (" + std::to_string(s.size() - i) + " more bytes)";
  return out;
}

std::string hashText(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  char b[32];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

std::string readFile(const std::string& path) {
  requireReadableFile(path, "file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fileError(path, 0, "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string xmlEscape(const std::string& s) {
  std::string r;
  r.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        r += "&amp;";
        break;
      case '<':
        r += "&lt;";
        break;
      case '>':
        r += "&gt;";
        break;
      case '"':
        r += "&quot;";
        break;
      case '\'':
        r += "&#39;";
        break;
      default:
        r += c;
    }
  }
  return r;
}

bool isSafeName(const std::string& s) {
  if (s.empty() || s.size() > 200 || s == "." || s == "..") return false;
  for (unsigned char c : s)
    if (!std::isalnum(c) && c != '_' && c != '.' && c != '+' && c != '-') return false;
  return true;
}

std::string utcTimestamp(std::time_t t) {
  char b[32];
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return b;
}

bool splitCellName(const std::string& cell, std::string& dataset, std::string& pipeline) {
  const std::size_t slash = cell.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == cell.size()) return false;
  dataset = cell.substr(0, slash);
  pipeline = cell.substr(slash + 1);
  return true;
}

}  // namespace bench
