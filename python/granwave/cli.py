"""The command lines of granwave's analysis package: the one argument
parser of the commands (tools/*.py and tools/paper, tools/packings,
tools/calibrate), whose module docstring is their help, the argparse types
of their options, run() (the one way a command ends on a file it cannot
read) and command() (what the thin commands of tools/ call)."""
import argparse
import math
import sys


def parser(doc):
    """The argument parser of every command of tools/, whose module
    docstring is its help: the first paragraph the description, the rest
    (if any) the epilog."""
    first, _, rest = doc.partition("\n\n")
    return argparse.ArgumentParser(description=first,
                                   formatter_class=argparse.RawDescriptionHelpFormatter,
                                   epilog=rest or None)


def positive(text):
    """argparse type of an option that is a finite number > 0 (a length, a
    time step, a frequency, a modulus)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError("%s is not a number" % text)
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError("%s must be a finite number > 0" % text)
    return value


def count(text):
    """argparse type of an option that is a whole number >= 1."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError("%s is not a whole number" % text)
    if value < 1:
        raise argparse.ArgumentTypeError("%s must be at least 1" % text)
    return value


def run(command):
    """Run a command's main() and return its exit code; a file it cannot
    open (missing, a directory, unreadable or unwritable, or not the output
    it should be: granwave.io.BadInput) ends it with one ERROR line naming the file, exit
    1, instead of a traceback."""
    from . import io as granwave_io
    try:
        return command()
    except OSError as e:
        sys.exit("ERROR: cannot open %s: %s" % (e.filename, e.strerror))
    except granwave_io.BadInput as e:
        sys.exit("ERROR: %s" % e)


def command(name):
    """Run the command of module granwave.NAME (its main()) and exit with
    its code: the whole of each tools/NAME.py."""
    import importlib
    sys.exit(run(importlib.import_module("granwave." + name).main))
