#include "src/history/identity_diff.h"

#include <map>

#include "src/util/text.h"

namespace bench {
namespace {

// Leaves of a JSON value by dotted path ("rpe.delta"), scalars and arrays as their JSON text.
void leaves(const nlohmann::json& j, const std::string& at, std::map<std::string, std::string>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) leaves(*it, at.empty() ? it.key() : at + "." + it.key(), out);
    return;
  }
  out[at] = j.is_string() ? j.get<std::string>() : j.dump();
}

const nlohmann::json& part(const nlohmann::json& spec, const char* a, const char* b = nullptr) {
  static const nlohmann::json none = nlohmann::json::object();
  if (!spec.is_object() || !spec.contains(a)) return none;
  const nlohmann::json& x = spec[a];
  if (!b) return x;
  return x.is_object() && x.contains(b) ? x[b] : none;
}

// "what: k a -> b, k2 (new) c" for the keys that differ, at most a few named.
void diff(const std::string& what, const nlohmann::json& before, const nlohmann::json& after, std::vector<std::string>& out,
          const std::vector<std::string>& skip = {}) {
  std::map<std::string, std::string> a, b;
  leaves(before, "", a);
  leaves(after, "", b);
  std::vector<std::string> items;
  auto skipped = [&](const std::string& k) {
    for (const std::string& s : skip)
      if (k == s || startsWith(k, s + ".")) return true;
    return false;
  };
  for (const auto& [k, v] : b) {
    if (skipped(k)) continue;
    const auto it = a.find(k);
    if (it == a.end())
      items.push_back(k + " " + clip(v, 40) + " (new)");
    else if (it->second != v)
      items.push_back(k + " " + clip(it->second, 40) + " -> " + clip(v, 40));
  }
  for (const auto& [k, v] : a)
    if (!skipped(k) && !b.count(k)) items.push_back(k + " " + clip(v, 40) + " (gone)");
  if (items.empty()) return;
  const std::size_t shown = 4;
  std::string s = what + ": ";
  for (std::size_t i = 0; i < items.size() && i < shown; ++i) s += (i ? ", " : "") + items[i];
  if (items.size() > shown) s += " and " + std::to_string(items.size() - shown) + " more";
  out.push_back(s);
}

}  // namespace

std::vector<std::string> identityChanges(const StoredRun& before, const StoredRun& after) {
  std::vector<std::string> out;
  diff("pipeline params", part(before.spec, "pipeline", "params"), part(after.spec, "pipeline", "params"), out);
  diff("pipeline", part(before.spec, "pipeline"), part(after.spec, "pipeline"), out, {"params", "name"});
  diff("dataset", part(before.spec, "dataset"), part(after.spec, "dataset"), out, {"name"});
  diff("evaluation", part(before.spec, "evaluation"), part(after.spec, "evaluation"), out);
  for (const char* k : {"threads", "timeout"})
    if (before.spec.is_object() && after.spec.is_object() && before.spec.value(k, nlohmann::json()) != after.spec.value(k, nlohmann::json()))
      out.push_back(std::string(k) + " " + before.spec.value(k, nlohmann::json()).dump() + " -> " + after.spec.value(k, nlohmann::json()).dump());
  // The data a loader found (frames, ground truth) changed though its spec did not.
  const std::string data_before = part(before.spec, "data_fingerprint").is_string() ? part(before.spec, "data_fingerprint").get<std::string>() : "";
  const std::string data_after = part(after.spec, "data_fingerprint").is_string() ? part(after.spec, "data_fingerprint").get<std::string>() : "";
  if (data_before != data_after) out.push_back("data (its frames or ground truth): " + data_before + " -> " + data_after);
  // Tools (COLMAP, ...) and the harness.
  nlohmann::json vb = before.versions.is_object() ? before.versions : nlohmann::json::object();
  nlohmann::json va = after.versions.is_object() ? after.versions : nlohmann::json::object();
  vb.erase("git_revision");
  va.erase("git_revision");
  diff("versions", vb, va, out);
  if (before.revision != after.revision) out.push_back("revision " + before.revision + " -> " + after.revision);
  return out;
}

}  // namespace bench
