// S-expressions as rcssserver writes and reads them: lists in parentheses, atoms separated by
// blanks, and double-quoted strings (team names in the trainer's see_global). One reader for the
// command parser (command.h) and the server client (rcss/): the nodes view the text they were
// read from, which must outlive them.
//
//   "(fullstate 3 (pmode play_on) ((b) 0 0 0 0))" -> list [atom fullstate, atom 3,
//       list [atom pmode, atom play_on], list [list [atom b], atom 0, atom 0, atom 0, atom 0]]
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace stormer::sim {

/// One node: an atom (`text`: its characters), a string (`text`: without the quotes) or a list
/// (`text`: the whole list, parentheses included; `items`: its nodes).
struct Sexp {
  enum class Kind : uint8_t { kAtom, kString, kList };
  Kind kind = Kind::kAtom;
  std::string_view text;
  std::vector<Sexp> items;

  bool is_list() const { return kind == Kind::kList; }
  bool is_atom() const { return kind == Kind::kAtom; }
  /// A list's first node if that is an atom, else "".
  std::string_view head() const {
    return is_list() && !items.empty() && items[0].is_atom() ? items[0].text : std::string_view();
  }
  /// The first node of a list that is a list headed by `name` (nullptr if none).
  const Sexp* Find(std::string_view name) const {
    for (const Sexp& s : items) {
      if (s.head() == name) return &s;
    }
    return nullptr;
  }
};

/// Reads every top-level list of `text` (blanks before, between and after them) into *out.
/// Returns false with *error set ("expected '(' at '...'", "missing ')'", "missing '\"'", "too
/// deeply nested": more than `max_depth` levels) for anything else; *out then holds the lists
/// read before the fault.
bool ReadSexps(std::string_view text, int max_depth, std::vector<Sexp>* out, std::string* error);

}  // namespace stormer::sim
