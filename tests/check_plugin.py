#!/usr/bin/python3
"""granwaveplugin.so alone provides granwave's styles: with
GRANWAVE_NO_BUILTIN=1 the launcher has none of them until `plugin load`,
and the plugin's styles give the same numbers as the built-in ones.

usage: check_plugin.py PLUGIN.so"""
import os
import sys
import tempfile

import deckcheck as dc

plugin = sys.argv[1]
scene = os.path.join(dc.DECKS, "wall_drive_scene.lmp")
with tempfile.TemporaryDirectory() as tmp:
    dc.run("wall_drive_scene.lmp", tmp, out="builtin.dump")
    os.environ["GRANWAVE_NO_BUILTIN"] = "1"
    try:
        dc.run("wall_drive_scene.lmp", tmp, out="none.dump")
        raise AssertionError("GRANWAVE_NO_BUILTIN=1 still has the built-in styles")
    except RuntimeError as err:
        assert "Unrecognized fix style 'wall/drive'" in str(err), str(err)
    log = dc.run("plugin_scene.lmp", tmp, plugin=plugin, scene=scene, out="plugin.dump")
    for style in ("fix style plugin wall/drive",):
        assert style in log, "plugin list lacks " + style
    _, builtin = dc.read_dump(tmp + "/builtin.dump")
    _, loaded = dc.read_dump(tmp + "/plugin.dump")
    assert (builtin == loaded).all(), "plugin styles differ from the built-in ones"
print("PASS: plugin load provides the styles, identical results")
