#include "src/config/yaml_reader.h"

#include <cstdlib>

#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace {

nlohmann::json nodeToJson(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined: return nullptr;
    case YAML::NodeType::Sequence: {
      nlohmann::json a = nlohmann::json::array();
      for (const auto& e : n) a.push_back(nodeToJson(e));
      return a;
    }
    case YAML::NodeType::Map: {
      nlohmann::json o = nlohmann::json::object();
      for (const auto& kv : n) o[kv.first.as<std::string>()] = nodeToJson(kv.second);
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

}  // namespace

std::string expandEnv(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '$' && i + 1 < s.size() && s[i + 1] == '{') {
      const std::size_t end = s.find('}', i);
      if (end == std::string::npos) throw Error("unclosed ${ in '" + s + "'");
      std::string name = s.substr(i + 2, end - i - 2), fallback;
      const std::size_t dash = name.find(":-");
      if (dash != std::string::npos) {
        fallback = name.substr(dash + 2);
        name = name.substr(0, dash);
      }
      const char* v = std::getenv(name.c_str());
      out += (v && *v) ? std::string(v) : fallback;
      i = end;
    } else {
      out += s[i];
    }
  }
  return out;
}

std::string YamlReader::where(const std::string& key) const {
  YAML::Mark m = node_.Mark();
  if (!key.empty() && node_.IsMap())
    for (const auto& kv : node_)
      if (kv.first.Scalar() == key) m = kv.first.Mark();
  if (m.line < 0) return file_;
  return file_ + ":" + std::to_string(m.line + 1);
}

void YamlReader::fail(const std::string& key, const std::string& message) const {
  throw Error(where(key) + ": " + keyPath(key) + ": " + message);
}

void YamlReader::allowKeys(const std::vector<std::string>& known) const {
  if (!node_.IsMap()) {
    if (node_.IsNull() || !node_.IsDefined()) return;
    throw Error(where("") + ": " + (path_.empty() ? std::string("the config") : path_) + ": must be a mapping of key: value");
  }
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    bool ok = false;
    for (const std::string& c : known) ok = ok || c == k;
    if (!ok) {
      std::string list;
      for (const std::string& c : known) list += (list.empty() ? "" : ", ") + c;
      throw Error(file_ + ":" + std::to_string(kv.first.Mark().line + 1) + ": " + keyPath(k) + ": unknown key (known: " + list + ")");
    }
  }
}

YamlReader YamlReader::child(const std::string& key) const { return YamlReader(node_[key], file_, keyPath(key)); }
YamlReader YamlReader::item(std::size_t i) const { return YamlReader(node_[i], file_, path_ + "[" + std::to_string(i) + "]"); }

std::string YamlReader::text(const std::string& key, const std::string& fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  if (!n.IsScalar()) fail(key, "must be a string");
  return expandEnv(n.Scalar());
}

std::string YamlReader::requiredText(const std::string& key) const {
  if (!has(key)) fail(key, "is required");
  return text(key, "");
}

double YamlReader::number(const std::string& key, double fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  double v;
  if (!n.IsScalar() || !parseDouble(n.Scalar(), v)) fail(key, "must be a number, not '" + (n.IsScalar() ? n.Scalar() : "a list or mapping") + "'");
  return v;
}

long YamlReader::integer(const std::string& key, long fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  long long v;
  if (!n.IsScalar() || !parseLong(n.Scalar(), v)) fail(key, "must be a whole number, not '" + (n.IsScalar() ? n.Scalar() : "a list or mapping") + "'");
  return static_cast<long>(v);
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
    if (!e.IsScalar() || !parseDouble(e.Scalar(), x)) fail(key, "must be a list of numbers");
    v.push_back(x);
  }
  return v;
}

nlohmann::json YamlReader::toJson() const { return nodeToJson(node_); }

std::map<std::string, std::string> YamlReader::keyLines() const {
  std::map<std::string, std::string> m;
  if (node_.IsMap())
    for (const auto& kv : node_) m[kv.first.Scalar()] = file_ + ":" + std::to_string(kv.first.Mark().line + 1);
  return m;
}

}  // namespace bench
