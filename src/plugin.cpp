/* ----------------------------------------------------------------------
   granwave launcher: `plugin` command
------------------------------------------------------------------------- */

#include "plugin.h"

#include "comm.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "modify.h"

#include <dlfcn.h>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace {

struct LoadedStyle {
  std::string style, name, info;
};

// styles registered so far in this process, for `plugin list`
std::vector<LoadedStyle> registered;

}    // namespace

void Plugin::command(int narg, char **arg)
{
  if (narg < 1) error->all(FLERR, "Illegal plugin command: expected load or list");
  const std::string cmd = arg[0];

  if (cmd == "load") {
    if (narg < 2) error->all(FLERR, "Illegal plugin load command: missing file name");
    for (int i = 1; i < narg; ++i) plugin_load(arg[i], lmp);
  } else if (cmd == "list") {
    if (narg != 1) error->all(FLERR, "Illegal plugin list command: unexpected argument");
    if (comm->me == 0) {
      utils::logmesg(lmp, "Currently loaded plugins\n");
      int n = 0;
      for (const auto &s : registered)
        utils::logmesg(lmp, "{:4}: {} style plugin {}\n", ++n, s.style, s.name);
    }
  } else {
    error->all(FLERR, "Illegal plugin command: unknown sub-command {}", cmd);
  }
}

void LAMMPS_NS::plugin_load(const char *file, LAMMPS *lmp)
{
  // RTLD_GLOBAL as upstream does, so the plugin resolves liblammps symbols
  // from the host process.
  dlerror();
  void *dso = dlopen(file, RTLD_NOW | RTLD_GLOBAL);
  if (!dso) lmp->error->all(FLERR, "Open of plugin file {} failed: {}", file, dlerror());

  dlerror();
  void *initfunc = dlsym(dso, "lammpsplugin_init");
  if (!initfunc) {
    std::string why = dlerror();
    dlclose(dso);
    lmp->error->all(FLERR, "Plugin symbol lookup failure in file {}: {}", file, why);
  }
  (*reinterpret_cast<lammpsplugin_initfunc>(initfunc))(lmp, dso,
                                                       reinterpret_cast<void *>(&plugin_register));
}

void LAMMPS_NS::plugin_register(lammpsplugin_t *plugin, void *ptr)
{
  auto lmp = static_cast<LAMMPS *>(ptr);
  const std::string style = plugin->style;

  if (style == "pair") {
    (*lmp->force->pair_map)[plugin->name] = reinterpret_cast<Force::PairCreator>(plugin->creator.v1);
  } else if (style == "fix") {
    (*lmp->modify->fix_map)[plugin->name] = reinterpret_cast<Modify::FixCreator>(plugin->creator.v2);
  } else if (style == "compute") {
    (*lmp->modify->compute_map)[plugin->name] =
        reinterpret_cast<Modify::ComputeCreator>(plugin->creator.v2);
  } else if (style == "command") {
    (*lmp->input->command_map)[plugin->name] =
        reinterpret_cast<Input::CommandCreator>(plugin->creator.v1);
  } else {
    lmp->error->all(FLERR, "Plugin style {} of {} is not supported by lmp_granwave", style,
                    plugin->name);
  }

  if (lmp->comm->me == 0 && plugin->handle)
    utils::logmesg(lmp, "Loading plugin: {} by {}\n", plugin->info, plugin->author);
  // styles entered again after `clear` are listed once
  for (const auto &s : registered)
    if (s.style == style && s.name == plugin->name) return;
  registered.push_back({style, plugin->name, plugin->info});
}
