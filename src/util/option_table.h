#pragma once
// One declaration per option (#14): an options struct's fields in one table — key, default
// (the struct's own value), range or choices, unit, one-line doc — from which its config block
// is read and checked (errors name file:line:key, through Params), its JSON is written and read
// back, and `bench params` and docs/params.md describe it. A struct's checks that involve
// several fields stay in the struct; everything about one field is here.
#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <type_traits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "src/util/option_error.h"
#include "src/util/params.h"

namespace bench {

// One option as `bench params` and the docs show it: independent of the struct it belongs to.
struct OptionInfo {
  std::string key, type, default_value, range, unit, doc;
  std::string flag = "";  // its command-line flag (bench eval --FLAG), when it has one
};

// How `bench params` shows an option of its own shape (OptionTable::custom): its type
// ("choice", "list", "[first, last]"), its default ("": written from the struct's own value) and
// its range.
struct OptionShape {
  std::string type, default_value, range;
};

// `bench params` output: a block's options as a Markdown table, or as aligned text.
std::string optionsMarkdown(const std::vector<OptionInfo>& options);
std::string optionsText(const std::vector<OptionInfo>& options);

// Shared by every table: the text of a number (shortest round trip) and of a range.
std::string optionNumberText(double v);
std::string optionRangeText(double lo, double hi, bool lo_open, bool whole);  // ">= 1", "> 0", "1 .. 8"
std::string optionRangePhrase(double lo, double hi, bool lo_open);            // "at least 1", "above 0", "between 1 and 8"

// A row's bounds when a value has no upper limit.
inline constexpr long kNoMax = 2147483647;  // what an int option holds
inline constexpr double kInf = std::numeric_limits<double>::infinity();

template <class T>
class OptionTable {
 public:
  OptionTable& integer(std::string key, std::function<int&(T&)> get, long lo, long hi, std::string doc, std::string unit = "") {
    return add({std::move(key), std::move(doc), std::move(unit), std::move(get), static_cast<double>(lo), static_cast<double>(hi), false, {}});
  }
  OptionTable& whole(std::string key, std::function<unsigned&(T&)> get, std::string doc) {
    return add({std::move(key), std::move(doc), "", std::move(get), 0.0, 4294967295.0, false, {}});
  }
  // lo_open: the value must be above lo (not equal to it).
  OptionTable& number(std::string key, std::function<double&(T&)> get, double lo, double hi, bool lo_open, std::string doc, std::string unit = "") {
    return add({std::move(key), std::move(doc), std::move(unit), std::move(get), lo, hi, lo_open, {}});
  }
  OptionTable& boolean(std::string key, std::function<bool&(T&)> get, std::string doc) {
    return add({std::move(key), std::move(doc), "", std::move(get), 0, 0, false, {}});
  }
  // required: an empty value is an error ("is required: DOC").
  OptionTable& text(std::string key, std::function<std::string&(T&)> get, std::string doc, bool required = false) {
    return add({std::move(key), std::move(doc), "", std::move(get), 0, 0, false, {}, required});
  }
  // Text that may be written as a whole number (`mem: 8000`).
  OptionTable& scalar(std::string key, std::function<std::string&(T&)> get, std::string doc) {
    Field f{std::move(key), std::move(doc), "", std::move(get), 0, 0, false, {}};
    f.scalar = true;
    return add(std::move(f));
  }
  OptionTable& texts(std::string key, std::function<std::vector<std::string>&(T&)> get, std::string doc) {
    return add({std::move(key), std::move(doc), "", std::move(get), 0, 0, false, {}});
  }
  OptionTable& choice(std::string key, std::function<std::string&(T&)> get, std::vector<std::string> choices, std::string doc) {
    return add({std::move(key), std::move(doc), "", std::move(get), 0, 0, false, std::move(choices)});
  }

  using Shape = OptionShape;
  // Reads a custom option from block p under `key` into T; the std::invalid_argument it throws is
  // the option's error, at its line (p.fail names it too).
  using CustomRead = std::function<void(Params& p, const std::string& key, T&)>;
  using CustomWrite = std::function<nlohmann::json(const T&)>;
  // An option of its own shape (an enum given by its name, a time offset that is "estimate" or
  // seconds, [first, last], a nested mapping): `read` is called when the block gives the key (not
  // null), `write` (optional) gives its JSON.
  OptionTable& custom(std::string key, Shape shape, CustomRead read, CustomWrite write, std::string doc, std::string unit = "") {
    Field f{std::move(key), std::move(doc), std::move(unit), std::monostate(), 0, 0, false, {}};
    f.read = std::move(read);
    f.write = std::move(write);
    f.shape = std::move(shape);
    return add(std::move(f));
  }
  // Attributes of the row added last. flag: its command-line flag (bench eval --NAME).
  OptionTable& flag(std::string name) {
    fields_.back().flag = std::move(name);
    return *this;
  }
  // Written by jsonOmittingDefaults even at its default (a run's identity was made with it).
  OptionTable& alwaysWritten() {
    fields_.back().always_written = true;
    return *this;
  }
  // A custom option read also when the block lacks it (a required key, a default that depends on
  // the rows above).
  OptionTable& readWhenAbsent() {
    fields_.back().read_absent = true;
    return *this;
  }
  // The rows `keys` of a part's own table (a pipeline's SURF options: SurfOptions::table()), in
  // that order, reaching the part through `part`: one declaration of each option for every
  // struct that holds the part. A key the part's table does not have is a programming error.
  template <class S>
  OptionTable& include(const OptionTable<S>& sub, std::function<S&(T&)> part, const std::vector<std::string>& keys) {
    for (const std::string& k : keys) {
      const auto it = std::find_if(sub.fields_.begin(), sub.fields_.end(), [&](const auto& f) { return f.key == k; });
      if (it == sub.fields_.end()) throw std::logic_error("OptionTable::include: no option " + k);
      Field f{it->key, it->doc, it->unit, {}, it->lo, it->hi, it->lo_open, it->choices, it->required, it->scalar};
      f.flag = it->flag;
      f.always_written = it->always_written;
      f.read_absent = it->read_absent;
      f.shape = it->shape;
      std::visit(
          [&](const auto& g) {
            if constexpr (std::is_same_v<std::decay_t<decltype(g)>, std::monostate>) {
              f.get = std::monostate();
              if (it->read) f.read = [r = it->read, part](Params& p, const std::string& k, T& o) { r(p, k, part(o)); };
              if (it->write) f.write = [w = it->write, part](const T& o) { return w(part(const_cast<T&>(o))); };
            } else {
              using Ref = decltype(g(std::declval<S&>()));
              f.get = std::function<Ref(T&)>([g, part](T& o) -> Ref { return g(part(o)); });
            }
          },
          it->get);
      add(std::move(f));
    }
    return *this;
  }

  // The same for a part that is a member of T (&SfmOptions::surf).
  template <class S>
  OptionTable& include(const OptionTable<S>& sub, S T::*member, const std::vector<std::string>& keys) {
    return include(sub, std::function<S&(T&)>([member](T& o) -> S& { return o.*member; }), keys);
  }
  // Every row of `sub`, the table of one part of T (SfmOptions::mapping), in its order.
  template <class S>
  OptionTable& part(S T::*member, const OptionTable<S>& sub) {
    return include(sub, member, sub.keys());
  }

  // Reads the options present in p into o, which holds the defaults; a value of the wrong type,
  // out of range or not among the choices is an error naming file:line:key. A key "block.name"
  // is `name` in the mapping `block` (evaluation.rpe.delta), whose other keys are errors.
  void read(Params& p, T& o) const {
    std::map<std::string, Params> blocks;
    for (const Field& f : fields_) {
      const std::size_t dot = f.key.find('.');
      if (dot == std::string::npos) {
        readField(p, f.key, f, o);
        continue;
      }
      const std::string block = f.key.substr(0, dot);
      auto it = blocks.find(block);
      if (it == blocks.end()) {
        it = blocks.emplace(block, p.child(block)).first;
        it->second.allowKeys(namesIn(block));
      }
      readField(it->second, f.key.substr(dot + 1), f, o);
    }
  }

  // One option given by its JSON value (a command-line flag's), checked as in a config block:
  // errors are InputErrors whose message says what the value must be.
  void set(T& o, const std::string& key, const nlohmann::json& value) const {
    nlohmann::json j = nlohmann::json::object();
    const std::size_t dot = key.find('.');
    (dot == std::string::npos ? j[key] : j[key.substr(0, dot)][key.substr(dot + 1)]) = value;
    Params p(j, "");
    read(p, o);
  }

  // The keys of the block itself: its own options and the names of its nested blocks.
  std::vector<std::string> blockKeys() const { return namesIn(""); }
  // The keys whose YAML scalars are text as written (text, choice and custom text rows).
  std::vector<std::string> textKeys() const {
    std::vector<std::string> k;
    for (const Field& f : fields_)
      if (std::holds_alternative<std::function<std::string&(T&)>>(f.get) || f.shape.type == "text" || f.shape.type == "choice") k.push_back(f.key);
    return k;
  }

  // The options present in p over the defaults o (a struct's own by default).
  T parsed(Params& p, T o = T()) const {
    read(p, o);
    return o;
  }

  // The first option of o that is out of range, not among its choices or required and empty:
  // "frames must be between 2 and 100000, not 1"; "" when every option is valid.
  std::string problem(const T& o) const { return firstProblem(o).second; }

  // What a struct's validate() does first: throws OptionError(key, prefix + problem) for the
  // first option problem() finds.
  void check(const T& o, const std::string& prefix) const {
    const auto [key, message] = firstProblem(o);
    if (!message.empty()) throw OptionError(key, prefix + message);
  }

 private:
  std::pair<std::string, std::string> firstProblem(const T& o) const {
    T& m = const_cast<T&>(o);
    for (const Field& f : fields_) {
      double v = 0;
      bool numeric = true;
      if (auto* g = std::get_if<std::function<int&(T&)>>(&f.get))
        v = (*g)(m);
      else if (auto* d = std::get_if<std::function<double&(T&)>>(&f.get))
        v = (*d)(m);
      else
        numeric = false;
      if (numeric && (!(v >= f.lo && v <= f.hi) || (f.lo_open && v == f.lo)))
        return {f.key, f.key + " must be " + optionRangePhrase(f.lo, f.hi, f.lo_open) + ", not " + optionNumberText(v)};
      if (auto* s = std::get_if<std::function<std::string&(T&)>>(&f.get)) {
        const std::string& v = (*s)(m);
        if (f.required && v.empty()) return {f.key, f.key + " is required: " + f.doc};
        if (!f.choices.empty() && std::find(f.choices.begin(), f.choices.end(), v) == f.choices.end()) {
          std::string all;
          for (const std::string& c : f.choices) all += (all.empty() ? "" : ", ") + c;
          return {f.key, f.key + " must be one of " + all + ", not '" + v + "'"};
        }
      }
    }
    return {"", ""};
  }

 public:
  std::vector<std::string> keys() const {
    std::vector<std::string> k;
    for (const Field& f : fields_) k.push_back(f.key);
    return k;
  }

  nlohmann::json toJson(const T& o) const { return json(o, false); }
  // Only the options that differ from T's defaults, and those marked alwaysWritten: the JSON a
  // run keeps, so that runs made before an option existed keep their identity.
  nlohmann::json jsonOmittingDefaults(const T& o) const { return json(o, true); }

  std::vector<OptionInfo> describe(const T& defaults) const {
    T& m = const_cast<T&>(defaults);
    std::vector<OptionInfo> out;
    for (const Field& f : fields_) {
      OptionInfo i{f.key, "", "", "", f.unit, f.doc};
      if (auto* g = std::get_if<std::function<int&(T&)>>(&f.get)) {
        i.type = "integer";
        i.default_value = std::to_string((*g)(m));
        i.range = optionRangeText(f.lo, f.hi, false, true);
      } else if (auto* u = std::get_if<std::function<unsigned&(T&)>>(&f.get)) {
        i.type = "integer";
        i.default_value = std::to_string((*u)(m));
        i.range = optionRangeText(f.lo, f.hi, false, true);
      } else if (auto* d = std::get_if<std::function<double&(T&)>>(&f.get)) {
        i.type = "number";
        i.default_value = optionNumberText((*d)(m));
        i.range = optionRangeText(f.lo, f.hi, f.lo_open, false);
      } else if (auto* b = std::get_if<std::function<bool&(T&)>>(&f.get)) {
        i.type = "boolean";
        i.default_value = (*b)(m) ? "true" : "false";
      } else if (auto* s = std::get_if<std::function<std::string&(T&)>>(&f.get)) {
        i.type = f.choices.empty() ? "text" : "choice";
        i.default_value = (*s)(m).empty() ? (f.required ? "(required)" : "\"\"") : (*s)(m);
        for (const std::string& c : f.choices) i.range += (i.range.empty() ? "" : " | ") + c;
      } else if (auto* l = std::get_if<std::function<std::vector<std::string>&(T&)>>(&f.get)) {
        i.type = "list of text";
        for (const std::string& x : (*l)(m)) i.default_value += (i.default_value.empty() ? "" : ", ") + x;
        if (i.default_value.empty()) i.default_value = "[]";
      } else {
        i.type = f.shape.type;
        i.range = f.shape.range;
        i.default_value = !f.shape.default_value.empty() ? f.shape.default_value : f.write ? jsonText(f.write(defaults)) : "";
      }
      i.flag = f.flag;
      out.push_back(std::move(i));
    }
    return out;
  }

 private:
  template <class U>
  friend class OptionTable;
  using Getter = std::variant<std::function<int&(T&)>, std::function<unsigned&(T&)>, std::function<double&(T&)>, std::function<bool&(T&)>,
                              std::function<std::string&(T&)>, std::function<std::vector<std::string>&(T&)>, std::monostate>;
  struct Field {
    std::string key, doc, unit;
    Getter get;
    double lo, hi;
    bool lo_open;
    std::vector<std::string> choices;
    bool required = false;
    bool scalar = false;  // text: a whole number is taken as written
    std::string flag;
    bool always_written = false, read_absent = false;
    CustomRead read;  // a custom row (get holds std::monostate)
    CustomWrite write;
    Shape shape;
  };
  // A custom row's JSON as `bench params` shows it: text as it is, a list of numbers "1, 2".
  static std::string jsonText(const nlohmann::json& v) {
    if (v.is_string()) return v.get<std::string>();
    if (v.is_number()) return optionNumberText(v.get<double>());
    if (!v.is_array()) return v.dump();
    std::string s;
    for (const nlohmann::json& x : v) s += (s.empty() ? "" : ", ") + (x.is_number() ? optionNumberText(x.get<double>()) : x.dump());
    return s.empty() ? "(none)" : s;
  }
  // The names in `block` ("": the top level, where a nested block is one name).
  std::vector<std::string> namesIn(const std::string& block) const {
    std::vector<std::string> names;
    for (const Field& f : fields_) {
      const std::size_t dot = f.key.find('.');
      const std::string b = dot == std::string::npos ? "" : f.key.substr(0, dot);
      const std::string name = block.empty() ? f.key.substr(0, dot) : f.key.substr(dot + 1);
      if (b == block || block.empty())
        if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
    return names;
  }
  nlohmann::json json(const T& o, bool omit_defaults) const {
    const T defaults{};
    nlohmann::json j = nlohmann::json::object();
    for (const Field& f : fields_) {
      if (!f.write && std::holds_alternative<std::monostate>(f.get)) continue;  // a custom row read only (a dataset's source)
      nlohmann::json v = valueJson(f, o);
      if (omit_defaults && !f.always_written && v == valueJson(f, defaults)) continue;
      const std::size_t dot = f.key.find('.');
      (dot == std::string::npos ? j[f.key] : j[f.key.substr(0, dot)][f.key.substr(dot + 1)]) = std::move(v);
    }
    return j;
  }
  static nlohmann::json valueJson(const Field& f, const T& o) {
    if (f.write) return f.write(o);
    nlohmann::json v;
    std::visit(
        [&](const auto& get) {
          if constexpr (!std::is_same_v<std::decay_t<decltype(get)>, std::monostate>)
            v = get(const_cast<T&>(o));  // the getters give references; nothing is written
        },
        f.get);
    return v;
  }
  // One row from block p, where it is called `name`.
  static void readField(Params& p, const std::string& name, const Field& f, T& o) {
    if (std::holds_alternative<std::monostate>(f.get)) {
      if (p.value(name).is_null() && !f.read_absent) return;
      try {
        f.read(p, name, o);
      } catch (const std::invalid_argument& e) {
        p.fail(name, e.what());
      }
    } else if (auto* g = std::get_if<std::function<int&(T&)>>(&f.get)) {
      int& v = (*g)(o);
      v = static_cast<int>(p.integer(name, v));  // what an int holds
      check(p, name, f, v);
    } else if (auto* u = std::get_if<std::function<unsigned&(T&)>>(&f.get)) {
      unsigned& v = (*u)(o);
      v = static_cast<unsigned>(p.integer(name, v, 0, 4294967295L));
    } else if (auto* d = std::get_if<std::function<double&(T&)>>(&f.get)) {
      double& v = (*d)(o);
      v = p.number(name, v);
      check(p, name, f, v);
    } else if (auto* b = std::get_if<std::function<bool&(T&)>>(&f.get)) {
      bool& v = (*b)(o);
      v = p.boolean(name, v);
    } else if (auto* s = std::get_if<std::function<std::string&(T&)>>(&f.get)) {
      std::string& v = (*s)(o);
      v = !f.choices.empty() ? p.choice(name, v, f.choices) : f.scalar ? p.scalarText(name, v) : p.text(name, v);
      if (f.required && v.empty()) p.fail(name, "is required: " + f.doc);
    } else if (auto* l = std::get_if<std::function<std::vector<std::string>&(T&)>>(&f.get)) {
      std::vector<std::string>& v = (*l)(o);
      v = p.texts(name, v);
    }
  }
  static void check(const Params& p, const std::string& name, const Field& f, double v) {
    if (v < f.lo || v > f.hi || (f.lo_open && v == f.lo))
      p.fail(name, f.key + " must be " + optionRangePhrase(f.lo, f.hi, f.lo_open) + ", not " + optionNumberText(v));
  }
  OptionTable& add(Field f) {
    fields_.push_back(std::move(f));
    return *this;
  }
  std::vector<Field> fields_;
};

}  // namespace bench
