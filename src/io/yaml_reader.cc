#include "src/io/yaml_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>

#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace {

nlohmann::json nodeToJson(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return nullptr;
    case YAML::NodeType::Sequence: {
      nlohmann::json a = nlohmann::json::array();
      for (const auto& e : n) a.push_back(nodeToJson(e));
      return a;
    }
    case YAML::NodeType::Map: {
      nlohmann::json o = nlohmann::json::object();
      for (const auto& kv : n) {
        if (!kv.first.IsScalar()) throw Error("a mapping key must be text, not a list or mapping");
        o[kv.first.Scalar()] = nodeToJson(kv.second);
      }
      return o;
    }
    case YAML::NodeType::Scalar: {
      const std::string s = n.Scalar();
      if (n.Tag() == "!") return s;  // quoted: a string
      if (s == "true" || s == "True" || s == "yes") return true;
      if (s == "false" || s == "False" || s == "no") return false;
      long long i;
      if (parseLong(s, i)) return i;
      double d;
      if (parseDouble(s, d)) return d;
      return expandEnv(s);
    }
  }
  return nullptr;
}

std::string scalarText(const YAML::Node& n) { return n.IsScalar() ? "'" + clip(n.Scalar()) + "'" : std::string("a list or mapping"); }

}  // namespace

namespace {
// The end of the ${...} that opens at `open` (the index of its '}'), counting nested braces.
std::size_t closingBrace(const std::string& s, std::size_t open) {
  int depth = 0;
  for (std::size_t i = open; i < s.size(); ++i) {
    if (s[i] == '{')
      ++depth;
    else if (s[i] == '}' && --depth == 0)
      return i;
  }
  return std::string::npos;
}
}  // namespace

std::string expandEnv(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '$' && i + 1 < s.size() && s[i + 1] == '{') {
      const std::size_t end = closingBrace(s, i + 1);
      if (end == std::string::npos) throw Error("unclosed ${ in '" + clip(s) + "'");
      std::string name = s.substr(i + 2, end - i - 2), fallback;
      const std::size_t dash = name.find(":-");
      const bool has_default = dash != std::string::npos;
      if (has_default) {
        fallback = expandEnv(name.substr(dash + 2));
        name = name.substr(0, dash);
      }
      if (name.empty() || name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
        throw Error("'${" + clip(name) + "}' is not an environment variable name");
      const char* v = std::getenv(name.c_str());
      if (v && *v)
        out += v;
      else if (has_default)
        out += fallback;
      else
        throw Error("${" + name + "} is not set (give a default with ${" + name + ":-value})");
      i = end;
    } else {
      out += s[i];
    }
  }
  return out;
}

void checkYamlDocument(const YAML::Node& root, const std::string& file, std::size_t max_nodes) {
  std::size_t visited = 0;
  std::vector<YAML::Node> stack = {root};
  while (!stack.empty()) {
    const YAML::Node n = stack.back();
    stack.pop_back();
    if (++visited > max_nodes)
      throw fileError(
          file, 0,
          "the config expands to more than " + std::to_string(max_nodes) + " values (YAML aliases repeated within each other?); refusing to read it");
    // Text that is not UTF-8 could be read but never written (a run's JSON, its identity).
    if (n.IsScalar() && !isUtf8(n.Scalar())) throw fileError(file, n.Mark().line + 1, "'" + clip(n.Scalar()) + "' is not UTF-8 text");
    if (n.IsMap()) {
      std::map<std::string, int> seen;
      for (const auto& kv : n) {
        const int line = kv.first.Mark().line + 1;
        if (!kv.first.IsScalar()) throw fileError(file, line, "a mapping key must be text, not a list or mapping");
        const std::string k = kv.first.Scalar();
        if (!isUtf8(k)) throw fileError(file, line, "the key '" + clip(k) + "' is not UTF-8 text");
        const auto [it, fresh] = seen.emplace(k, line);
        if (!fresh)
          throw fileError(file, line, "key '" + clip(k) + "' is given twice in one mapping (first at line " + std::to_string(it->second) + ")");
        stack.push_back(kv.second);
      }
    } else if (n.IsSequence()) {
      for (const auto& e : n) stack.push_back(e);
    }
  }
}

YAML::Mark YamlReader::mark(const std::string& key) const {
  YAML::Mark m = node_.Mark();
  if (!key.empty() && node_.IsMap())
    for (const auto& kv : node_)
      if (kv.first.Scalar() == key) m = kv.first.Mark();
  return m;
}

SourceLine YamlReader::line(const std::string& key) const {
  const YAML::Mark m = mark(key);
  return {file_, m.line < 0 ? 0 : m.line + 1};
}

std::string YamlReader::where(const std::string& key) const { return line(key).text(); }

void YamlReader::fail(const std::string& key, const std::string& message) const { throw InputError(line(key), keyPath(key), message); }

void YamlReader::allowKeys(const std::vector<std::string>& known) const {
  if (!node_.IsMap()) {
    if (node_.IsNull() || !node_.IsDefined()) return;
    throw InputError(line(""), path_.empty() ? std::string("the config") : path_, "must be a mapping of key: value");
  }
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    bool ok = false;
    for (const std::string& c : known) ok = ok || c == k;
    if (!ok) {
      std::string list;
      for (const std::string& c : known) list += (list.empty() ? "" : ", ") + c;
      throw InputError({file_, kv.first.Mark().line + 1}, keyPath(k), "unknown key (known: " + list + ")");
    }
  }
}

YamlReader YamlReader::child(const std::string& key) const { return YamlReader(node_[key], file_, keyPath(key)); }
YamlReader YamlReader::item(std::size_t i) const { return YamlReader(node_[i], file_, path_ + "[" + std::to_string(i) + "]"); }

std::string YamlReader::text(const std::string& key, const std::string& fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  if (!n.IsScalar()) fail(key, "must be a string");
  try {
    return expandEnv(n.Scalar());
  } catch (const Error& e) {
    fail(key, e.what());
  }
}

std::string YamlReader::requiredText(const std::string& key) const {
  if (!has(key)) fail(key, "is required");
  return text(key, "");
}

double YamlReader::number(const std::string& key, double fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  double v;
  if (!n.IsScalar() || !parseDouble(n.Scalar(), v)) fail(key, "must be a number, not " + scalarText(n));
  if (!std::isfinite(v)) fail(key, "must be a finite number, not " + scalarText(n));
  return v;
}

long long YamlReader::integer(const std::string& key, long long fallback, long long lo, long long hi) const {
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  long long v;
  if (!n.IsScalar() || !parseLong(n.Scalar(), v)) fail(key, "must be a whole number, not " + scalarText(n));
  if (v < lo || v > hi) fail(key, "must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", not " + scalarText(n));
  return v;
}

bool YamlReader::boolean(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  const std::string s = n.IsScalar() ? n.Scalar() : "";
  if (s == "true" || s == "True" || s == "yes") return true;
  if (s == "false" || s == "False" || s == "no") return false;
  fail(key, "must be true or false");
}

std::vector<double> YamlReader::numbers(const std::string& key) const {
  const YAML::Node n = node_[key];
  if (!n.IsSequence()) fail(key, "must be a list of numbers");
  std::vector<double> v;
  for (const auto& e : n) {
    double x;
    if (!e.IsScalar() || !parseDouble(e.Scalar(), x)) fail(key, "must be a list of numbers, not with " + scalarText(e));
    if (!std::isfinite(x)) fail(key, "must be a list of finite numbers, not with " + scalarText(e));
    v.push_back(x);
  }
  return v;
}

std::vector<long long> YamlReader::integers(const std::string& key, long long lo, long long hi) const {
  const YAML::Node n = node_[key];
  if (!n.IsSequence()) fail(key, "must be a list of whole numbers");
  std::vector<long long> v;
  for (const auto& e : n) {
    long long x;
    if (!e.IsScalar() || !parseLong(e.Scalar(), x)) fail(key, "must be a list of whole numbers, not with " + scalarText(e));
    if (x < lo || x > hi) fail(key, "values must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", not " + scalarText(e));
    v.push_back(x);
  }
  return v;
}

std::vector<std::string> YamlReader::texts(const std::string& key) const {
  const YAML::Node n = node_[key];
  if (!n.IsSequence()) fail(key, "must be a list of strings");
  std::vector<std::string> v;
  for (const auto& e : n) {
    if (!e.IsScalar()) fail(key, "must be a list of strings, not with a list or mapping");
    try {
      v.push_back(expandEnv(e.Scalar()));
    } catch (const Error& err) {
      fail(key, err.what());
    }
  }
  return v;
}

nlohmann::json YamlReader::toJson() const {
  try {
    return nodeToJson(node_);
  } catch (const Error& e) {
    throw InputError(line(""), path_.empty() ? std::string("config") : path_, e.what());
  }
}

namespace {
void addKeyLines(const YAML::Node& n, const std::string& file, const std::string& prefix, std::map<std::string, SourceLine>& m) {
  if (!n.IsMap()) return;
  for (const auto& kv : n) {
    const std::string k = prefix + kv.first.Scalar();
    m[k] = {file, kv.first.Mark().line + 1};
    addKeyLines(kv.second, file, k + ".", m);
  }
}
}  // namespace

std::map<std::string, SourceLine> YamlReader::keyLines() const {
  std::map<std::string, SourceLine> m;
  addKeyLines(node_, file_, "", m);
  return m;
}

Params YamlReader::params(const std::vector<std::string>& text_keys) const {
  if (!node_.IsMap()) return Params(toJson(), path_, {}, line(""));
  nlohmann::json j = nlohmann::json::object();
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    const bool text_key = std::find(text_keys.begin(), text_keys.end(), k) != text_keys.end();
    j[k] = text_key && kv.second.IsScalar() ? nlohmann::json(text(k, "")) : child(k).toJson();  // errors at the key's line
  }
  return Params(std::move(j), path_, keyLines(), line(""));
}

}  // namespace bench
