#!/usr/bin/python3
"""granwaveplugin.so alone provides granwave's styles: with
GRANWAVE_NO_BUILTIN=1 the launcher has none of them until `plugin load`,
and the plugin's styles give the same numbers as the built-in ones. The
plugin command behaves as upstream's (tests/decks/plugin_semantics.lmp):
a missing file is reported and skipped, a second load ignored, unload and
clear remove the styles, list shows what is loaded.

usage: check_plugin.py PLUGIN.so INPUTS_DIR"""
import os
import sys
import tempfile

import deckcheck as dc

plugin, inputs = sys.argv[1], sys.argv[2]
scene = os.path.join(dc.DECKS, "engine_scene.lmp")
with tempfile.TemporaryDirectory() as tmp:
    dc.run("engine_scene.lmp", tmp, inputs=inputs, out="builtin.dump")
    os.environ["GRANWAVE_NO_BUILTIN"] = "1"
    try:
        dc.run("engine_scene.lmp", tmp, inputs=inputs, out="none.dump")
        raise AssertionError("GRANWAVE_NO_BUILTIN=1 still has the built-in styles")
    except RuntimeError as err:
        assert "Unrecognized pair style 'hertz/lattice'" in str(err), str(err)
    log = dc.run("plugin_scene.lmp", tmp, plugin=plugin, wrapped=scene, inputs=inputs,
                 out="plugin.dump")
    for style in ("pair style plugin hertz/lattice", "fix style plugin gear5",
                  "fix style plugin wall/drive", "fix style plugin LATTICE_BONDS"):
        assert style in log, "plugin list lacks " + style
    _, builtin = dc.read_dump(tmp + "/builtin.dump")
    _, loaded = dc.read_dump(tmp + "/plugin.dump")
    assert (builtin == loaded).all(), "plugin styles differ from the built-in ones"
    log = dc.run("plugin_semantics.lmp", tmp, plugin=plugin)
    for line in ("Open of file ./no-such-plugin.so failed",
                 "Ignoring load of pair style hertz/lattice: must unload existing hertz/lattice "
                 "plugin first",
                 "Unloading pair style hertz/lattice",
                 "Ignoring unload of pair style lj/cut: not from a plugin",
                 "SEMANTICS DONE"):
        assert line in log, "plugin_semantics.lmp: no line " + line
    lists = log.split("Currently loaded plugins")[1:]
    assert len(lists) == 3, lists
    assert "pair style plugin hertz/lattice" in lists[0]
    assert "pair style plugin hertz/lattice" not in lists[1] and "fix style plugin gear5" in lists[1]
    assert "style plugin" not in lists[2].split("SEMANTICS")[0], "plugin clear left styles"
    assert "compiled for LAMMPS version" not in log, "a same-version plugin reports a mismatch"
print("PASS: plugin load provides the styles, identical results; upstream's plugin semantics")
