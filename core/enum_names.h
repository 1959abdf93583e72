#pragma once
// The names of an enum's values, kept in one table that both parsing and printing read,
// so the "accepted:" list of an error message is always the real one:
//
//   constexpr EnumName<LuBackend> kLuBackendNames[] = {{LuBackend::kUmfpack, "umfpack"}, ...};
//   LuBackend ParseLuBackend(const std::string& text) {
//     return ParseEnum(text, kLuBackendNames, "--lu", "backend");
//   }
//   std::string ToString(LuBackend b) { return EnumToString(b, kLuBackendNames); }
#include <cstddef>
#include <string>

#include "core/error.h"

namespace rdfl {

template <class E>
struct EnumName {
  E value;
  const char* name;
};

// "a, b, c": the names in table order.
template <class E, std::size_t N>
std::string EnumNameList(const EnumName<E> (&names)[N]) {
  std::string list;
  for (std::size_t i = 0; i < N; ++i) list += (i ? ", " : "") + std::string(names[i].name);
  return list;
}

// The value named `text`; otherwise InputError "FLAG: unknown WHAT 'text' (accepted: a, b, c)".
template <class E, std::size_t N>
E ParseEnum(const std::string& text, const EnumName<E> (&names)[N], const std::string& flag,
            const std::string& what) {
  for (const EnumName<E>& n : names)
    if (text == n.name) return n.value;
  throw InputError(
      Cat(flag, ": unknown ", what, " ", Quoted(text), " (accepted: ", EnumNameList(names), ")"));
}

template <class E, std::size_t N>
std::string EnumToString(E value, const EnumName<E> (&names)[N]) {
  for (const EnumName<E>& n : names)
    if (n.value == value) return n.name;
  return "?";
}

}  // namespace rdfl
