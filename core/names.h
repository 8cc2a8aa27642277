// One name table per enumerated choice, and one parse and one name for all of them, with one error
// wording (docs/ARCHITECTURE.md, "Described once"):
//   constexpr NameTable<Formulation, 2> kFormulationNames{{{Formulation::merged_sa, "merged_sa"}, ...}};
//   name_of(kFormulationNames, f)                       → "merged_sa"
//   parse_name(kFormulationNames, text, "api.formulation") → the value, or
//     ConfigError `api.formulation = "x": must be "merged_sa" or "per_transition"` (each name with its
//     meaning in parentheses when the table gives one).
//   requires: a table names every value of its enum once (name_of throws std::logic_error on a
//             value it lacks: our bug).
//   ensures:  parse_name(t, name_of(t, e), w) == e; an unknown text is a ConfigError naming `what`
//             and listing every name, in table order.
#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "core/error.h"

namespace apibrm {

template <class E>
struct Named {
  E value;
  const char* name;
  const char* meaning = "";  // shown in the error after the name, e.g. "1 - gamma(1 - d_t)"
};

template <class E, std::size_t N>
using NameTable = std::array<Named<E>, N>;

// The name of e; std::logic_error when the table lacks it (a table out of step with its enum).
template <class E, std::size_t N>
const char* name_of(const NameTable<E, N>& table, E e) {
  for (const Named<E>& n : table)
    if (n.value == e) return n.name;
  throw std::logic_error("name_of: a value without a name in its table");
}

// "\"a\", \"b\" or \"c\"", each with its meaning when given.
template <class E, std::size_t N>
std::string names_text(const NameTable<E, N>& table) {
  std::string out;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) out += i + 1 == N ? " or " : ", ";
    out += std::string("\"") + table[i].name + "\"";
    if (*table[i].meaning) out += std::string(" (") + table[i].meaning + ")";
  }
  return out;
}

// The value named text; ConfigError naming `what` (a config key, or a flag: "--interval") otherwise.
template <class E, std::size_t N>
E parse_name(const NameTable<E, N>& table, const std::string& text, const std::string& what) {
  for (const Named<E>& n : table)
    if (text == n.name) return n.value;
  // A config key reads `key = "x"`, a flag `--flag x`.
  const std::string given = what.rfind("--", 0) == 0 ? what + " " + text : what + " = \"" + text + "\"";
  throw ConfigError(given + ": must be " + names_text(table));
}

}  // namespace apibrm
