/* ----------------------------------------------------------------------
   granwave launcher: the `plugin` command, behaving as upstream LAMMPS's
   PLUGIN package does for the styles a plugin of granwave's kind provides
   (pair, fix, compute, command): a file that cannot be opened or has no
   lammpsplugin_init is reported and skipped, a style already loaded from
   a plugin is not loaded again, a plugin compiled for another LAMMPS
   version says so, `unload` removes a style and deletes its instances,
   `clear` unloads all. The launcher's built-in styles are not plugins: they
   are not listed, cannot be unloaded, and a plugin of the same name
   overrides them with a warning.
------------------------------------------------------------------------- */

#include "launcher_plugin.h"

#include "comm.h"
#include "compute.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"

#include <cstring>
#include <dlfcn.h>
#include <map>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace {

struct LoadedStyle {
  std::string style, name;
  void *handle;
};

// styles loaded from plugins, in load order, and the styles each DSO still
// provides (closed when none is left)
std::vector<LoadedStyle> loaded;
std::map<void *, int> dso_styles;

bool is_loaded(const std::string &style, const std::string &name)
{
  for (const auto &s : loaded)
    if (s.style == style && s.name == name) return true;
  return false;
}

template <class Map, class Creator>
void enter(LAMMPS *lmp, Map *map, const char *what, const char *name, Creator creator,
           bool from_plugin)
{
  if (from_plugin && map->count(name) && lmp->comm->me == 0)
    lmp->error->warning(FLERR, "Overriding built-in {} style {} from plugin", what, name);
  (*map)[name] = creator;
}

// the instances of a style being unloaded must go before its code does
void delete_instances(LAMMPS *lmp, const std::string &style, const std::string &name)
{
  if (style == "pair") {
    if (lmp->force->pair_style && name == lmp->force->pair_style)
      lmp->force->create_pair("none", 0);
  } else if (style == "fix") {
    for (int i = lmp->modify->nfix - 1; i >= 0; i--)
      if (name == lmp->modify->fix[i]->style)
        lmp->modify->delete_fix(std::string(lmp->modify->fix[i]->id));
  } else if (style == "compute") {
    for (int i = lmp->modify->ncompute - 1; i >= 0; i--)
      if (name == lmp->modify->compute[i]->style)
        lmp->modify->delete_compute(std::string(lmp->modify->compute[i]->id));
  }
}

void unload(LAMMPS *lmp, const std::string &style, const std::string &name, bool verbose)
{
  const int me = lmp->comm->me;
  if (style != "pair" && style != "fix" && style != "compute" && style != "command") {
    if (me == 0)
      utils::logmesg(lmp, "Ignoring unload: {} is not a supported plugin style\n", style);
    return;
  }
  auto entry = loaded.begin();
  while (entry != loaded.end() && !(entry->style == style && entry->name == name)) ++entry;
  if (entry == loaded.end()) {
    if (me == 0)
      utils::logmesg(lmp, "Ignoring unload of {} style {}: not from a plugin\n", style, name);
    return;
  }
  void *handle = entry->handle;
  loaded.erase(entry);
  if (verbose && me == 0) utils::logmesg(lmp, "Unloading {} style {}\n", style, name);

  delete_instances(lmp, style, name);
  if (style == "pair")
    lmp->force->pair_map->erase(name);
  else if (style == "fix")
    lmp->modify->fix_map->erase(name);
  else if (style == "compute")
    lmp->modify->compute_map->erase(name);
  else
    lmp->input->command_map->erase(name);
  if (--dso_styles[handle] == 0) {
    dso_styles.erase(handle);
    dlclose(handle);
  }
}

}    // namespace

void granwave::PluginCommand::command(int narg, char **arg)
{
  if (narg < 1) error->all(FLERR, "Illegal plugin command: expected load, unload, clear or list");
  const std::string cmd = arg[0];

  if (cmd == "load") {
    if (narg < 2) error->all(FLERR, "Illegal plugin load command: missing file name");
    for (int i = 1; i < narg; ++i) plugin_load(arg[i], lmp);
  } else if (cmd == "unload") {
    if (narg != 3) error->all(FLERR, "Illegal plugin unload command: expected STYLE NAME");
    unload(lmp, arg[1], arg[2], true);
  } else if (cmd == "clear") {
    plugin_clear(lmp);
  } else if (cmd == "list") {
    if (comm->me == 0) {
      utils::logmesg(lmp, "Currently loaded plugins\n");
      int n = 0;
      for (const auto &s : loaded)
        utils::logmesg(lmp, "{:4}: {} style plugin {}\n", ++n, s.style, s.name);
    }
  } else {
    error->all(FLERR, "Illegal plugin command: unknown sub-command {}", cmd);
  }
}

int granwave::plugin_load(const char *file, LAMMPS *lmp)
{
  const int me = lmp->comm->me;
  // RTLD_GLOBAL as upstream does, so the plugin resolves liblammps symbols
  // from the host process
  dlerror();
  void *dso = dlopen(file, RTLD_NOW | RTLD_GLOBAL);
  if (!dso) {
    if (me == 0) utils::logmesg(lmp, "Open of file {} failed: {}\n", file, dlerror());
    return 0;
  }
  dlerror();
  void *initfunc = dlsym(dso, "lammpsplugin_init");
  if (!initfunc) {
    const std::string why = dlerror();
    dlclose(dso);
    if (me == 0)
      utils::logmesg(lmp, "Plugin symbol lookup failure in file {}: {}\n", file, why);
    return 0;
  }
  (*reinterpret_cast<lammpsplugin_initfunc>(initfunc))(lmp, dso,
                                                       reinterpret_cast<void *>(&plugin_register));
  return 1;
}

void granwave::plugin_register(lammpsplugin_t *plugin, void *ptr)
{
  auto lmp = static_cast<LAMMPS *>(ptr);
  const int me = lmp->comm->me;
  const std::string style = plugin->style;
  const bool from_plugin = plugin->handle != nullptr;

  if (from_plugin) {
    if (is_loaded(style, plugin->name)) {
      if (me == 0)
        utils::logmesg(lmp,
                       "Ignoring load of {} style {}: must unload existing {} plugin first\n",
                       style, plugin->name, plugin->name);
      return;
    }
    if (me == 0) {
      utils::logmesg(lmp, "Loading plugin: {} by {}\n", plugin->info, plugin->author);
      if (plugin->version && std::strcmp(plugin->version, lmp->version) != 0)
        utils::logmesg(lmp, "  compiled for LAMMPS version {}, loaded into LAMMPS version {}\n",
                       plugin->version, lmp->version);
    }
  }

  if (style == "pair")
    enter(lmp, lmp->force->pair_map, "pair", plugin->name,
          reinterpret_cast<Force::PairCreator>(plugin->creator.v1), from_plugin);
  else if (style == "fix")
    enter(lmp, lmp->modify->fix_map, "fix", plugin->name,
          reinterpret_cast<Modify::FixCreator>(plugin->creator.v2), from_plugin);
  else if (style == "compute")
    enter(lmp, lmp->modify->compute_map, "compute", plugin->name,
          reinterpret_cast<Modify::ComputeCreator>(plugin->creator.v2), from_plugin);
  else if (style == "command")
    enter(lmp, lmp->input->command_map, "command", plugin->name,
          reinterpret_cast<Input::CommandCreator>(plugin->creator.v1), from_plugin);
  else {
    if (me == 0)
      utils::logmesg(lmp, "Loading plugins for {} styles not yet implemented\n", style);
    return;
  }

  if (from_plugin) {
    loaded.push_back({style, plugin->name, plugin->handle});
    ++dso_styles[plugin->handle];
  }
}

void granwave::plugin_clear(LAMMPS *lmp)
{
  while (!loaded.empty()) unload(lmp, loaded.front().style, loaded.front().name, false);
}

void granwave::plugin_forget(LAMMPS *)
{
  for (const auto &entry : dso_styles) dlclose(entry.first);
  loaded.clear();
  dso_styles.clear();
}
