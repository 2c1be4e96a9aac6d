#pragma once
// Small text helpers for the line-oriented file formats.
#include <string>
#include <vector>

namespace bench {

// Splits on spaces, tabs and (optionally) commas; empty fields dropped.
std::vector<std::string> splitFields(const std::string& line, bool commas = false);
// Strict number parse: the whole field must be a number ("nan"/"inf" are accepted and returned).
bool parseDouble(const std::string& s, double& out);
bool parseLong(const std::string& s, long long& out);
std::string trim(const std::string& s);
bool startsWith(const std::string& s, const std::string& prefix);
bool endsWith(const std::string& s, const std::string& suffix);
// Reads a whole file; throws bench::Error naming the file when it cannot.
std::string readFile(const std::string& path);

}  // namespace bench
