#!/usr/bin/python3
"""granwaveplugin.so alone provides granwave's styles: with
GRANWAVE_NO_BUILTIN=1 the launcher has none of them until `plugin load`,
and the plugin's styles give the same numbers as the built-in ones.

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
    log = dc.run("plugin_scene.lmp", tmp, plugin=plugin, scene=scene, inputs=inputs,
                 out="plugin.dump")
    for style in ("pair style plugin hertz/lattice", "fix style plugin gear5",
                  "fix style plugin wall/drive", "fix style plugin LATTICE_BONDS"):
        assert style in log, "plugin list lacks " + style
    _, builtin = dc.read_dump(tmp + "/builtin.dump")
    _, loaded = dc.read_dump(tmp + "/plugin.dump")
    assert (builtin == loaded).all(), "plugin styles differ from the built-in ones"
print("PASS: plugin load provides the styles, identical results")
