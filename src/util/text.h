#pragma once
// Small text helpers for the line-oriented file formats.
#include <ctime>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace bench {

// Splits on spaces, tabs and (optionally) commas; empty fields dropped.
std::vector<std::string> splitFields(const std::string& line, bool commas = false);
// Strict number parse: the whole field must be a number ("nan"/"inf" are accepted and returned).
bool parseDouble(const std::string& s, double& out);
// The same without copies, for bulk readers: the fields of `line` as views into it (`out` is
// reused), and a number that must fill the whole field (what strtod accepts, faster).
void splitFieldViews(std::string_view line, bool commas, std::vector<std::string_view>& out);
bool parseDoubleView(std::string_view s, double& out);
bool parseLong(const std::string& s, long long& out);
std::string trim(const std::string& s);
bool startsWith(const std::string& s, const std::string& prefix);
bool endsWith(const std::string& s, const std::string& suffix);
// The lines of a text file with their 1-based numbers, trimmed. Comments: lines starting with
// '#' are skipped; with `inline_comments`, everything after a '#' is dropped too. Empty lines are
// kept only with `keep_empty` (a COLMAP image's empty POINTS2D line matters). Throws naming the
// file ("cannot open <what>") when it cannot be read.
std::vector<std::pair<long, std::string>> readLines(const std::string& path, const std::string& what, bool inline_comments, bool keep_empty);
// At most `max` bytes of `s` for a message: bytes that are not printable text become '?', and a
// longer text ends with "... (N more bytes)". Messages never echo unbounded or binary input.
std::string clip(const std::string& s, std::size_t max = 200);
// The length of the well-formed UTF-8 sequence at s[i] (RFC 3629: no overlong forms, no
// surrogates, at most U+10FFFF), 0 when there is none.
std::size_t utf8Length(std::string_view s, std::size_t i);
// Whether every byte of s belongs to such a sequence.
bool isUtf8(std::string_view s);
// Text from outside (a program's output, a file name) as valid UTF-8 of the same length in
// characters: every byte that is not part of a well-formed sequence, and every control byte but
// a line break or a tab, becomes U+FFFD. The one place such text is made safe to record.
std::string validText(std::string_view s);
// FNV-1a, 64 bits, as 16 hex digits (identities and fingerprints, not security).
std::string hashText(const std::string& s);
// `x` with `decimals` digits after the point ("%.*f").
std::string fixed(double x, int decimals);
// "a, b, c": the names of a list, for messages that say what is accepted.
template <class Names>
std::string joinNames(const Names& names, const std::string& separator = ", ") {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : separator) + std::string(n);
  return s;
}
// For HTML and SVG text and attributes: & < > " ' escaped.
std::string xmlEscape(const std::string& s);
// Reads a whole file; throws bench::Error naming the file when it cannot.
std::string readFile(const std::string& path);
// A time as ISO 8601 in UTC, to the second: 2026-12-24T09:15:14Z.
std::string utcTimestamp(std::time_t t);

// A name that is also a folder name: 1-200 letters, digits and _ . + -, not "." or "..".
bool isSafeName(const std::string& s);
// A cell's name "DATASET/PIPELINE" split at its first slash; false when a side is empty.
bool splitCellName(const std::string& cell, std::string& dataset, std::string& pipeline);

}  // namespace bench
