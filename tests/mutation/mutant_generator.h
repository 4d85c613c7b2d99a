// SPDX-License-Identifier: MIT
//
// Mutants written by a program rather than by the people who write the tests: the usual
// one-token bugs, found in every line of a source file that can hold them. scripts/mutate runs
// them (--generated) as it runs tests/mutants.txt.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace illum::mutation {

struct Mutant {
  std::string file;      // as given, relative to the repository
  int line = 0;          // 1-based
  std::string op;        // the operator's name: "relational", "logical", ...
  std::string original;  // the whole line
  std::string mutated;   // the whole line as the mutant has it
};

// Every mutant of one file's text: relational and equality operators swapped (< and <=, > and
// >=, == and !=), && and || swapped, a ! dropped, + and -, * and / swapped, an integer
// constant off by one (not in a row of a data table), a one-line `if (...) return` branch
// never taken, an expression
// statement deleted, the two arguments of a two-argument call swapped, a min, max or clamp
// removed. Comments, preprocessor lines and string literals are left alone, and a line that
// occurs more than once in the file is skipped (a mutant names its line by its text).
std::vector<Mutant> mutantsOf(const std::string& file, const std::string& text);

// count of them, or all when there are fewer, chosen with seed: the same seed and text give
// the same sample, in the order of the file.
std::vector<Mutant> sample(std::vector<Mutant> mutants, std::size_t count, std::uint32_t seed);

}  // namespace illum::mutation
