#include "src/util/params.h"

#include "src/util/error.h"

namespace bench {

Params::Params(nlohmann::json values, std::string where, std::map<std::string, std::string> lines)
    : values_(values.is_null() ? nlohmann::json::object() : std::move(values)), where_(std::move(where)), lines_(std::move(lines)) {
  if (!values_.is_object()) throw Error(where_ + ": must be a mapping of option: value");
}

void Params::fail(const std::string& key, const std::string& message) const {
  const auto it = lines_.find(key);
  const std::string loc = it != lines_.end() ? it->second + ": " : std::string();
  throw Error(loc + where_ + "." + key + ": " + message);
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
  return v->get<double>();
}

long Params::integer(const std::string& key, long fallback) {
  const nlohmann::json* v = find(key);
  if (!v) return fallback;
  if (!v->is_number_integer()) fail(key, "must be a whole number");
  return v->get<long>();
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

std::string Params::choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& choices) {
  const std::string s = text(key, fallback);
  for (const std::string& c : choices)
    if (c == s) return s;
  std::string all;
  for (const std::string& c : choices) all += (all.empty() ? "" : ", ") + c;
  fail(key, "must be one of " + all + ", not '" + s + "'");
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
