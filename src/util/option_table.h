#pragma once
// One declaration per option (#14): an options struct's fields in one table — key, default
// (the struct's own value), range or choices, unit, one-line doc — from which its config block
// is read and checked (errors name file:line:key, through Params), its JSON is written and read
// back, and `bench params` and docs/params.md describe it. A struct's checks that involve
// several fields stay in the struct; everything about one field is here.
#include <algorithm>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "src/util/params.h"

namespace bench {

// One option as `bench params` and the docs show it: independent of the struct it belongs to.
struct OptionInfo {
  std::string key, type, default_value, range, unit, doc;
};

// `bench params` output: a block's options as a Markdown table, or as aligned text.
std::string optionsMarkdown(const std::vector<OptionInfo>& options);
std::string optionsText(const std::vector<OptionInfo>& options);

// Shared by every table: the text of a number (shortest round trip) and of a range.
std::string optionNumberText(double v);
std::string optionRangeText(double lo, double hi, bool lo_open, bool whole);  // ">= 1", "> 0", "1 .. 8"
std::string optionRangePhrase(double lo, double hi, bool lo_open);            // "at least 1", "above 0", "between 1 and 8"

// An option of a struct out of its table's range (or not among its choices), thrown by the
// struct's validate(): names the option, so that Params::failCheck gives its file:line:key.
class OptionError : public std::invalid_argument {
 public:
  OptionError(std::string key, const std::string& what) : std::invalid_argument(what), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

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
  // The rows `keys` of a part's own table (a pipeline's SURF options: SurfOptions::table()), in
  // that order, reaching the part through `part`: one declaration of each option for every
  // struct that holds the part. A key the part's table does not have is a programming error.
  template <class S>
  OptionTable& include(const OptionTable<S>& sub, std::function<S&(T&)> part, const std::vector<std::string>& keys) {
    for (const std::string& k : keys) {
      const auto it = std::find_if(sub.fields_.begin(), sub.fields_.end(), [&](const auto& f) { return f.key == k; });
      if (it == sub.fields_.end()) throw std::logic_error("OptionTable::include: no option " + k);
      Field f{it->key, it->doc, it->unit, {}, it->lo, it->hi, it->lo_open, it->choices, it->required, it->scalar};
      std::visit(
          [&](const auto& g) {
            using Ref = decltype(g(std::declval<S&>()));
            f.get = std::function<Ref(T&)>([g, part](T& o) -> Ref { return g(part(o)); });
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
  // out of range or not among the choices is an error naming file:line:key.
  void read(Params& p, T& o) const {
    for (const Field& f : fields_) {
      if (auto* g = std::get_if<std::function<int&(T&)>>(&f.get)) {
        int& v = (*g)(o);
        v = static_cast<int>(p.integer(f.key, v));  // what an int holds
        check(p, f, v);
      } else if (auto* u = std::get_if<std::function<unsigned&(T&)>>(&f.get)) {
        unsigned& v = (*u)(o);
        v = static_cast<unsigned>(p.integer(f.key, v, 0, 4294967295L));
      } else if (auto* d = std::get_if<std::function<double&(T&)>>(&f.get)) {
        double& v = (*d)(o);
        v = p.number(f.key, v);
        check(p, f, v);
      } else if (auto* b = std::get_if<std::function<bool&(T&)>>(&f.get)) {
        bool& v = (*b)(o);
        v = p.boolean(f.key, v);
      } else if (auto* s = std::get_if<std::function<std::string&(T&)>>(&f.get)) {
        std::string& v = (*s)(o);
        v = !f.choices.empty() ? p.choice(f.key, v, f.choices) : f.scalar ? p.scalarText(f.key, v) : p.text(f.key, v);
        if (f.required && v.empty()) p.fail(f.key, "is required: " + f.doc);
      } else if (auto* l = std::get_if<std::function<std::vector<std::string>&(T&)>>(&f.get)) {
        std::vector<std::string>& v = (*l)(o);
        v = p.texts(f.key, v);
      }
    }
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

  nlohmann::json toJson(const T& o) const {
    T& m = const_cast<T&>(o);  // the getters give references; nothing is written
    nlohmann::json j = nlohmann::json::object();
    for (const Field& f : fields_) std::visit([&](const auto& get) { j[f.key] = get(m); }, f.get);
    return j;
  }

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
      }
      out.push_back(std::move(i));
    }
    return out;
  }

 private:
  template <class U>
  friend class OptionTable;
  using Getter = std::variant<std::function<int&(T&)>, std::function<unsigned&(T&)>, std::function<double&(T&)>, std::function<bool&(T&)>,
                              std::function<std::string&(T&)>, std::function<std::vector<std::string>&(T&)>>;
  struct Field {
    std::string key, doc, unit;
    Getter get;
    double lo, hi;
    bool lo_open;
    std::vector<std::string> choices;
    bool required = false;
    bool scalar = false;  // text: a whole number is taken as written
  };
  static void check(const Params& p, const Field& f, double v) {
    if (v < f.lo || v > f.hi || (f.lo_open && v == f.lo))
      p.fail(f.key, f.key + " must be " + optionRangePhrase(f.lo, f.hi, f.lo_open) + ", not " + optionNumberText(v));
  }
  OptionTable& add(Field f) {
    fields_.push_back(std::move(f));
    return *this;
  }
  std::vector<Field> fields_;
};

}  // namespace bench
