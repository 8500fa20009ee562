/* ----------------------------------------------------------------------
   granwave launcher: Debian's LAMMPS library plus granwave's styles.

   Accepts every command-line flag of lmp (the LAMMPS constructor parses
   them). Styles are registered through granwave::register_styles, the same
   function the plugin's lammpsplugin_init calls; GRANWAVE_NO_BUILTIN=1
   skips that, leaving `plugin load granwaveplugin.so` to provide them.

   `clear` recreates LAMMPS's style tables and no hook tells a library user,
   so the launcher reads the top-level input itself, line by line as
   Input::file() does, runs each command with Input::one() and registers
   the styles again whenever the style tables lost them. A `clear` inside
   an included file runs within LAMMPS's include, out of the launcher's
   reach: an include whose file clears and then uses a granwave style stops
   with an ERROR that says so, before it runs.

   With a LAMMPS whose errors are exceptions (GRANWAVE_LAMMPS_EXCEPTIONS,
   detected by CMakeLists.txt), they are caught as upstream's main does:
   LAMMPS has printed the ERROR line; screen and log are flushed and the
   launcher exits 1 (MPI_Abort for an error of one rank).
------------------------------------------------------------------------- */

#include "granwave_register.h"
#include "launcher_plugin.h"

#include "comm.h"
#include "error.h"
#if defined(GRANWAVE_LAMMPS_EXCEPTIONS)
#include "exceptions.h"
#endif
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "variable.h"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mpi.h>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace {

Command *plugin_command_creator(LAMMPS *lmp)
{
  return new granwave::PluginCommand(lmp);
}

bool builtin_disabled()
{
  const char *env = std::getenv("GRANWAVE_NO_BUILTIN");
  return env && std::strcmp(env, "1") == 0;
}

void register_builtin(LAMMPS *lmp)
{
  if (!builtin_disabled()) granwave::register_styles(lmp, nullptr, &granwave::plugin_register);
}

// A new Force may well sit at the old one's address: ask its table instead.
bool styles_lost(LAMMPS *lmp)
{
  return !builtin_disabled() && lmp->force->pair_map->count("hertz/lattice") == 0;
}

// the names of granwave's styles, as register_styles hands them out
std::set<std::string> style_names;
void record_name(lammpsplugin_t *plugin, void *)
{
  style_names.insert(plugin->name);
}

// ${name} and $x of an index, string or equal variable, as LAMMPS would
// substitute them in an include command
std::string substitute(LAMMPS *lmp, const std::string &text)
{
  std::string out;
  for (size_t i = 0; i < text.size(); i++) {
    if (text[i] != '$' || i + 1 == text.size()) {
      out += text[i];
      continue;
    }
    size_t end = i + 2;
    std::string name(1, text[i + 1]);
    if (text[i + 1] == '{') {
      end = text.find('}', i + 2);
      if (end == std::string::npos) return text;
      name = text.substr(i + 2, end - i - 2);
      end++;
    }
    const char *value = lmp->input->variable->retrieve(name.c_str());
    out += value ? value : text.substr(i, end - i);
    i = end - 1;
  }
  return out;
}

// First line of FILE that uses a granwave style, itself or through a file
// it includes; with after_clear only lines after a `clear`, whose line goes
// to clear_line. 0 if none.
int style_line(LAMMPS *lmp, const std::string &file, bool after_clear, int &clear_line)
{
  FILE *in = std::fopen(file.c_str(), "r");
  if (!in) return 0;    // LAMMPS's include reports it
  char buf[4096];
  int line = 0, found = 0, nested = 0;
  clear_line = 0;
  while (!found && std::fgets(buf, sizeof(buf), in)) {
    line++;
    std::string text(buf);
    std::istringstream words(text.substr(0, text.find('#')));
    std::string word;
    if (!(words >> word)) continue;
    if (word == "clear") clear_line = line;
    if (after_clear && !clear_line) continue;
    std::string first = word, next;
    do
      if (style_names.count(word)) found = line;
    while (words >> word);
    std::istringstream again(text);
    if (first == "include" && again >> word >> next &&
        style_line(lmp, substitute(lmp, next), false, nested))
      found = line;
  }
  std::fclose(in);
  return found;
}

void check_include(LAMMPS *lmp, const std::string &command)
{
  std::istringstream words(command);
  std::string word, file;
  if (!(words >> word) || word != "include" || !(words >> file)) return;
  int lines[2] = {0, 0};
  if (lmp->comm->me == 0) lines[0] = style_line(lmp, substitute(lmp, file), true, lines[1]);
  MPI_Bcast(lines, 2, MPI_INT, 0, lmp->world);
  if (lines[0])
    lmp->error->all(FLERR,
                    "{}: the clear in line {} removes granwave's styles, which line {} uses; "
                    "lmp_granwave restores them only after a clear in the top-level input: "
                    "move the clear there, before the include",
                    substitute(lmp, file), lines[1], lines[0]);
}

// Next command of the top-level input on rank 0, with LAMMPS's rules: a
// final '&' joins the next line, an odd number of triple quotes continues
// the text after one white-space character (the newline). False at end of
// file.
bool read_command(FILE *in, std::string &command)
{
  command.clear();
  char buf[4096];
  while (in && std::fgets(buf, sizeof(buf), in)) {
    command += buf;
    if (command.back() != '\n') continue;    // longer than buf
    size_t end = command.find_last_not_of(" \t\r\n\f\v");
    if (end != std::string::npos && command[end] == '&') {
      command.erase(end);
      continue;
    }
    size_t triples = 0;
    for (size_t p = command.find("\"\"\""); p != std::string::npos;
         p = command.find("\"\"\"", p + 3))
      ++triples;
    if (triples % 2) {
      command.erase(end + 2);
      continue;
    }
    command.erase(end == std::string::npos ? 0 : end + 1);
    return true;
  }
  return !command.empty();
}

void run_input(LAMMPS *lmp)
{
  int me;
  MPI_Comm_rank(lmp->world, &me);
  std::string command;
  while (true) {
    // lmp->infile follows jump; include reads its file with Input::file()
    int n = (me == 0 && read_command(lmp->infile, command)) ? command.size() + 1 : 0;
    MPI_Bcast(&n, 1, MPI_INT, 0, lmp->world);
    if (n == 0) break;
    command.resize(n - 1);
    MPI_Bcast(&command[0], n - 1, MPI_CHAR, 0, lmp->world);
    check_include(lmp, command);
    lmp->input->one(command);
    std::istringstream words(command);
    std::string first;
    if (words >> first && first == "clear") granwave::plugin_forget(lmp);
    if (styles_lost(lmp)) register_builtin(lmp);
  }
  // at end of file: Input::file() reports a jump to a label never found
  lmp->input->file();
}

// the launcher's whole run of one input
void run(LAMMPS *&lmp, int argc, char **argv)
{
  lmp = new LAMMPS(argc, argv, MPI_COMM_WORLD);
  // command_map survives `clear`, so the plugin command stays available
  (*lmp->input->command_map)["plugin"] = &plugin_command_creator;
  register_builtin(lmp);
  granwave::register_styles(lmp, nullptr, &record_name);
  run_input(lmp);
  delete lmp;
  lmp = nullptr;
}

#if defined(GRANWAVE_LAMMPS_EXCEPTIONS)
void flush_output(LAMMPS *lmp)
{
  if (!lmp) return;
  if (lmp->screen) std::fflush(lmp->screen);
  if (lmp->logfile) std::fflush(lmp->logfile);
}
#endif

}    // namespace

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  LAMMPS *lmp = nullptr;
#if defined(GRANWAVE_LAMMPS_EXCEPTIONS)
  try {
    run(lmp, argc, argv);
  } catch (LAMMPSAbortException &ae) {
    flush_output(lmp);
#if defined(GRANWAVE_LAMMPS_GET_UNIVERSE)
    MPI_Abort(ae.get_universe(), 1);
#else
    MPI_Abort(ae.universe, 1);
#endif
  } catch (LAMMPSException &) {
    flush_output(lmp);
    MPI_Barrier(MPI_COMM_WORLD);
    MPI_Finalize();
    return 1;
  } catch (std::exception &e) {
    flush_output(lmp);
    std::fprintf(stderr, "Exception: %s\n", e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
#else
  run(lmp, argc, argv);
#endif
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return 0;
}
