#include "src/util/params.h"

#include "src/util/option_table.h"

#include <cctype>
#include <cmath>

#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {

Params::Params(nlohmann::json values, std::string where, std::map<std::string, std::string> lines)
    : values_(values.is_null() ? nlohmann::json::object() : std::move(values)), where_(std::move(where)), lines_(std::move(lines)) {
  if (!values_.is_object()) throw Error(where_ + ": must be a mapping of option: value");
}

void Params::fail(const std::string& key, const std::string& message) const {
  const auto it = lines_.find(key);
  const std::string loc = it != lines_.end() ? it->second + ": " : std::string();
  throw Error(loc + where_ + (key.empty() ? "" : "." + key) + ": " + message);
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
    if (!e.is_string()) fail(key, "must be a list of strings, not " + clip(e.dump()));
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

void Params::finish() const {
  for (auto it = values_.begin(); it != values_.end(); ++it)
    if (!used_.count(it.key())) {
      std::string known;
      for (const std::string& k : used_) known += (known.empty() ? "" : ", ") + k;
      fail(it.key(), "unknown option (known: " + known + ")");
    }
}

}  // namespace bench
