#pragma once
// Typed reading of YAML nodes with errors naming the file, line and key path.
#include <yaml-cpp/yaml.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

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
  double number(const std::string& key, double fallback) const;
  long integer(const std::string& key, long fallback) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::vector<double> numbers(const std::string& key) const;  // a sequence of numbers

  // The node as JSON, and "file:line" of each direct key (for Params error messages).
  nlohmann::json toJson() const;
  std::map<std::string, std::string> keyLines() const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  std::string where(const std::string& key) const;  // "file:line"
  std::string keyPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

 private:
  YAML::Node node_;
  std::string file_, path_;
};

// ${VAR} and ${VAR:-default} in a string, from the environment.
std::string expandEnv(const std::string& s);

}  // namespace bench
