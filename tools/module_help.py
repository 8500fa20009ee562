"""What the modules of tools/ say when run directly (and the parser of the
commands that document themselves in their docstring): they have no command
line of their own (tools/paper, tools/packings and the executable .py files
are the command lines). `python3 tools/MODULE.py [--help]`
prints the module's summary and which command uses it, and exits 0; any
other argument is an error (exit 2). run() is the commands' one way to
end on a file they cannot read."""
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
    it should be:
    granwave_io.BadInput) ends it with one ERROR line naming the file, exit
    1, instead of a traceback."""
    import granwave_io
    try:
        return command()
    except OSError as e:
        sys.exit("ERROR: cannot open %s: %s" % (e.filename, e.strerror))
    except granwave_io.BadInput as e:
        sys.exit("ERROR: %s" % e)


def main(doc, use):
    """Call as `if __name__ == "__main__": module_help.main(__doc__, USE)`."""
    print(doc.strip().split("\n\n")[0])
    print("\nA module without a command line of its own: %s" % use)
    if sys.argv[1:] not in ([], ["-h"], ["--help"]):
        print("ERROR: no options (%s)" % " ".join(sys.argv[1:]), file=sys.stderr)
        sys.exit(2)
    sys.exit(0)


if __name__ == "__main__":
    main(__doc__, "the commands of tools/ use it for their parser and their ERROR lines")
