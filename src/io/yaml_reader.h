#pragma once
// Typed reading of YAML nodes with errors naming the file, line and key path.
#include <yaml-cpp/yaml.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/util/error.h"
#include "src/util/params.h"

namespace bench {

class YamlReader {
 public:
  YamlReader(YAML::Node node, std::string file, std::string path) : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

  // Keys of a mapping must be among `known`; throws naming the first unknown key and its line.
  void allowKeys(const std::vector<std::string>& known) const;
  bool has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull(); }
  YamlReader child(const std::string& key) const;
  YamlReader item(std::size_t i) const;
  std::size_t size() const { return node_.size(); }
  bool isSequence() const { return node_.IsSequence(); }
  bool isMap() const { return node_.IsMap(); }

  std::string text(const std::string& key, const std::string& fallback) const;
  std::string requiredText(const std::string& key) const;
  double number(const std::string& key, double fallback) const;  // finite
  // A whole number within [lo, hi]: "3.7", an overflow or a value out of range is an error.
  long long integer(const std::string& key, long long fallback, long long lo, long long hi) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::vector<double> numbers(const std::string& key) const;  // a sequence of finite numbers
  std::vector<long long> integers(const std::string& key, long long lo, long long hi) const;
  std::vector<std::string> texts(const std::string& key) const;  // a sequence of strings

  // The node as JSON, and the line of each key (those of nested mappings as "block.key").
  nlohmann::json toJson() const;
  std::map<std::string, SourceLine> keyLines() const;
  // The mapping as a block of options with its lines. A scalar of `text_keys` stays text as
  // written (a name `2024` or `01` is not the number 2024 or 1).
  Params params(const std::vector<std::string>& text_keys = {}) const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  SourceLine line(const std::string& key) const;    // of the key (of the node, when the key is absent)
  std::string where(const std::string& key) const;  // "file:line"
  YAML::Mark mark(const std::string& key) const;    // of the key (0-based line and column)
  std::string keyPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& path() const { return path_; }

 private:
  YAML::Node node_;
  std::string file_, path_;
};

// ${VAR} and ${VAR:-default} in a string, from the environment; defaults may nest
// (${A:-${B:-x}}). ${VAR} of an unset (or empty) VAR without a default is an error.
std::string expandEnv(const std::string& s);

// A parsed YAML document checked before it is read: a key given twice in one mapping is an
// error naming both lines, and a document whose aliases expand past `max_nodes` nodes (a
// "billion laughs") is refused before anything walks it.
void checkYamlDocument(const YAML::Node& root, const std::string& file, std::size_t max_nodes = 200000);

}  // namespace bench
