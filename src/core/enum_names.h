#pragma once
// An enum's names in one table, from which both directions come: the name a value is written as
// (reports, metrics.json, the run record) and the value a name in a config or on a command line
// stands for. A name is then spelt in one place, and a value added to the enum without a name
// shows as "?" instead of as another value's name.
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace bench {

template <class E>
struct EnumName {
  E value;
  const char* name;
};

// The name of v ("?" when the table has none).
template <class E, std::size_t N>
const char* enumName(const EnumName<E> (&names)[N], E v) {
  for (const EnumName<E>& n : names)
    if (n.value == v) return n.name;
  return "?";
}

// The value named s, if any.
template <class E, std::size_t N>
std::optional<E> enumValue(const EnumName<E> (&names)[N], std::string_view s) {
  for (const EnumName<E>& n : names)
    if (s == n.name) return n.value;
  return std::nullopt;
}

// The names as an error lists them: "a, b or c" (last = " or "), "a, b, c" (last = ", ").
template <class E, std::size_t N>
std::string enumNamesText(const EnumName<E> (&names)[N], const char* last = " or ") {
  std::string t;
  for (std::size_t i = 0; i < N; ++i) t += (i == 0 ? "" : i + 1 == N ? last : ", ") + std::string(names[i].name);
  return t;
}

// The value named s; otherwise std::invalid_argument "KEY must be a, b or c, not 's'".
template <class E, std::size_t N>
E parseEnum(const EnumName<E> (&names)[N], const std::string& s, const char* key) {
  if (const std::optional<E> v = enumValue(names, s)) return *v;
  throw std::invalid_argument(std::string(key) + " must be " + enumNamesText(names) + ", not '" + s + "'");
}

}  // namespace bench
