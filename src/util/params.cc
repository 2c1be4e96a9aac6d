#include "src/util/params.h"

#include "src/util/option_table.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace {
// A value in a message: its JSON, clipped; text that is not UTF-8 (a flag's bytes) shown with
// replacement characters, never an exception of its own.
std::string shown(const nlohmann::json& v) { return clip(v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)); }
}  // namespace

Params::Params(nlohmann::json values, std::string where, std::map<std::string, SourceLine> lines, SourceLine at)
    : values_(values.is_null() ? nlohmann::json::object() : std::move(values)),
      where_(std::move(where)),
      lines_(std::move(lines)),
      at_(std::move(at)) {
  if (!values_.is_object()) throw InputError(at_, where_, "must be a mapping of option: value");
}

std::string Params::path(const std::string& key) const { return key.empty() ? where_ : where_.empty() ? key : where_ + "." + key; }

void Params::fail(const std::string& key, const std::string& message) const {
  const auto it = lines_.find(key);
  throw InputError(it != lines_.end() ? it->second : at_, path(key), message);
}

const nlohmann::json& Params::value(const std::string& key) {
  static const nlohmann::json null;
  const nlohmann::json* v = find(key);
  return v ? *v : null;
}

Params Params::child(const std::string& key) {
  const nlohmann::json& v = value(key);
  if (!v.is_null() && !v.is_object()) fail(key, "must be a mapping of key: value");
  std::map<std::string, SourceLine> lines;
  const std::string prefix = key + ".";
  for (const auto& [k, l] : lines_)
    if (k.rfind(prefix, 0) == 0) lines[k.substr(prefix.size())] = l;
  const auto it = lines_.find(key);
  return Params(v, path(key), std::move(lines), it != lines_.end() ? it->second : at_);
}

std::vector<double> Params::numbers(const std::string& key) {
  const nlohmann::json& v = value(key);
  std::vector<double> out;
  if (v.is_null()) return out;
  if (!v.is_array()) fail(key, "must be a list of numbers");
  for (const nlohmann::json& e : v) {
    if (!e.is_number()) fail(key, "must be a list of numbers, not with " + shown(e));
    if (!std::isfinite(e.get<double>())) fail(key, "must be a list of finite numbers, not with " + shown(e));
    out.push_back(e.get<double>());
  }
  return out;
}

std::vector<long long> Params::integers(const std::string& key, long long lo, long long hi) {
  const nlohmann::json& v = value(key);
  std::vector<long long> out;
  if (v.is_null()) return out;
  if (!v.is_array()) fail(key, "must be a list of whole numbers");
  for (const nlohmann::json& e : v) {
    if (!e.is_number_integer() || (e.is_number_unsigned() && e.get<unsigned long long>() > static_cast<unsigned long long>(hi)))
      fail(key, "must be a list of whole numbers, not with " + shown(e));
    const long long x = e.get<long long>();
    if (x < lo || x > hi) fail(key, "values must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", not " + std::to_string(x));
    out.push_back(x);
  }
  return out;
}

const nlohmann::json* Params::find(const std::string& key) {
  used_.insert(key);
  const auto it = values_.find(key);
  return it == values_.end() ? nullptr : &*it;
}

double Params::number(const std::string& key, double fallback) {
  const nlohmann::json* v = find(key);
  if (!v) return fallback;
  if (!v->is_number()) fail(key, "must be a number");
  const double d = v->get<double>();
  if (!std::isfinite(d)) fail(key, "must be a finite number");
  return d;
}

long Params::integer(const std::string& key, long fallback, long lo, long hi) {
  const nlohmann::json* v = find(key);
  if (!v) return fallback;
  if (!v->is_number_integer()) fail(key, "must be a whole number");
  if (v->is_number_unsigned() && v->get<unsigned long long>() > static_cast<unsigned long long>(hi))
    fail(key, "must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", not " + v->dump());
  const long x = v->get<long>();
  if (x < lo || x > hi) fail(key, "must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", not " + std::to_string(x));
  return x;
}

void Params::failCheck(const std::exception& e) const {
  if (const auto* o = dynamic_cast<const OptionError*>(&e)) fail(o->key(), e.what());
  fail("", e.what());  // a member no config sets (its own range): no key to name
}

bool Params::boolean(const std::string& key, bool fallback) {
  const nlohmann::json* v = find(key);
  if (!v) return fallback;
  if (!v->is_boolean()) fail(key, "must be true or false");
  return v->get<bool>();
}

std::string Params::text(const std::string& key, const std::string& fallback) {
  const nlohmann::json* v = find(key);
  if (!v) return fallback;
  if (!v->is_string()) fail(key, "must be a string");
  return v->get<std::string>();
}

std::string Params::scalarText(const std::string& key, const std::string& fallback) {
  const nlohmann::json* v = find(key);
  if (!v) return fallback;
  if (v->is_number_integer()) return v->dump();
  if (!v->is_string()) fail(key, "must be a string");
  return v->get<std::string>();
}

std::vector<std::string> Params::texts(const std::string& key, const std::vector<std::string>& fallback) {
  const nlohmann::json* v = find(key);
  if (!v) return fallback;
  if (!v->is_array()) fail(key, "must be a list of strings");
  std::vector<std::string> out;
  for (const nlohmann::json& e : *v) {
    if (!e.is_string()) fail(key, "must be a list of strings, not " + shown(e));
    out.push_back(e.get<std::string>());
  }
  return out;
}

std::string Params::choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& choices) {
  const std::string s = text(key, fallback);
  for (const std::string& c : choices)
    if (c == s) return s;
  std::string all;
  for (const std::string& c : choices) all += (all.empty() ? "" : ", ") + c;
  fail(key, "must be one of " + all + ", not '" + clip(s) + "'");
}

void Params::allowKeys(const std::vector<std::string>& known) const {
  for (auto it = values_.begin(); it != values_.end(); ++it)
    if (std::find(known.begin(), known.end(), it.key()) == known.end()) fail(it.key(), "unknown key (known: " + joinNames(known) + ")");
}

void Params::finish() const {
  for (auto it = values_.begin(); it != values_.end(); ++it)
    if (!used_.count(it.key())) {
      std::string known;
      for (const std::string& k : used_) known += (known.empty() ? "" : ", ") + k;
      fail(it.key(), "unknown option (known: " + known + ")");
    }
}

}  // namespace bench
