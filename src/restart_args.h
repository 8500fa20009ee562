/* -*- c++ -*- ----------------------------------------------------------
   granwave: the arguments that define a fix's restart state.

   A fix whose state (drive origins, lock-in sums, fitted front rows, energy
   balance) goes into a restart file writes, ahead of that state, the
   arguments that define it. When a fix with the same ID and style is
   defined on a restarted system, LAMMPS hands it the stored state; the fix
   compares the stored arguments with its own and stops on the first that
   differs, because that state belongs to another definition.
   LAMMPS-free, header-only (tests/unit/test_restart_args.cpp).
------------------------------------------------------------------------- */

#ifndef GRANWAVE_RESTART_ARGS_H
#define GRANWAVE_RESTART_ARGS_H

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace granwave {

// opens every tagged record; a restart record of an older granwave, whose
// first value is a clock time, never equals it
constexpr double RESTART_TAG = 0x1p1000;

struct RestartArg {
  std::string name;
  double value;
  // a choice (group, dimension, shape): value is an index into choices
  std::vector<std::string> choices;
  // a text (fix or compute ID): value is its hash, shown is the text itself
  std::string shown;
};

// FNV-1a, 52 bits, so that the hash is exact in a double
inline double text_hash(const std::string &s)
{
  uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return static_cast<double>(h & ((1ULL << 52) - 1));
}

// the choices of a group argument from LAMMPS's group table, which has
// holes where groups were deleted: ngroup names, indexed as LAMMPS does
inline std::vector<std::string> group_choices(char *const *names, int ngroup)
{
  std::vector<std::string> out;
  for (int i = 0, seen = 0; seen < ngroup; i++) {
    if (names[i]) seen++;
    out.emplace_back(names[i] ? names[i] : "");
  }
  return out;
}

class RestartArgs {
 public:
  RestartArgs &number(const std::string &name, double value)
  {
    args.push_back({name, value, {}, {}});
    return *this;
  }
  RestartArgs &choice(const std::string &name, int index, std::vector<std::string> choices)
  {
    args.push_back({name, static_cast<double>(index), std::move(choices), {}});
    return *this;
  }
  RestartArgs &text(const std::string &name, const std::string &value)
  {
    args.push_back({name, text_hash(value), {}, value.empty() ? "(none)" : value});
    return *this;
  }

  // the record's head: tag, count, values
  std::vector<double> encode() const
  {
    std::vector<double> out = {RESTART_TAG, static_cast<double>(args.size())};
    for (const auto &a : args) out.push_back(a.value);
    return out;
  }

  // values the head takes in a record
  int size() const { return static_cast<int>(args.size()) + 2; }

  // "" when the stored head matches these arguments, else what differs
  // ("freq: restart file 100, this command 200"); the state follows the head
  std::string mismatch(const double *stored) const
  {
    if (stored[0] != RESTART_TAG)
      return "the restart file's record has no arguments (written by an older granwave)";
    if (stored[1] != static_cast<double>(args.size()))
      return "the restart file's record has " + show_number(stored[1]) +
          " arguments, this version " + std::to_string(args.size());
    for (size_t k = 0; k < args.size(); k++) {
      const auto &a = args[k];
      if (stored[k + 2] == a.value) continue;
      return a.name + ": restart file " + show(a, stored[k + 2]) + ", this command " +
          show(a, a.value);
    }
    return "";
  }

 private:
  std::vector<RestartArg> args;

  static std::string show_number(double v)
  {
    // the shortest text that reads back exactly: as the number was typed
    std::string best;
    for (int p = 1; p <= 17; p++) {
      char buf[32];
      snprintf(buf, sizeof(buf), "%.*g", p, v);
      if (std::strtod(buf, nullptr) == v && (best.empty() || strlen(buf) < best.size()))
        best = buf;
    }
    return best;
  }

  static std::string show(const RestartArg &a, double v)
  {
    if (!a.choices.empty()) {
      const int i = static_cast<int>(v);
      if (i >= 0 && i < static_cast<int>(a.choices.size()) && i == v) return a.choices[i];
      return "#" + show_number(v);
    }
    if (!a.shown.empty()) return v == a.value ? a.shown : "another ID";
    return show_number(v);
  }
};

// The state that follows the head of a restart record; when the head does
// not match args, stop(why) with what differs and what to do, as one line:
// "frequency: restart file 100, this command 200; the stored sums ...".
template <class Stop>
const double *restart_state(const RestartArgs &args, const char *buf, const std::string &what,
                            Stop stop)
{
  const double *list = reinterpret_cast<const double *>(buf);
  const std::string why = args.mismatch(list);
  if (!why.empty())
    stop(why + "; the restart file holds the " + what + " of that definition: define it as " +
         "before to continue, or give the fix another ID to start afresh");
  return list + args.size();
}

}    // namespace granwave

#endif
