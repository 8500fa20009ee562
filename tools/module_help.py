"""What the modules of tools/ say when run directly (and the parser of the
commands that document themselves in their docstring): they have no command
line of their own (tools/paper, tools/packings and the executable .py files
are the command lines). `python3 tools/MODULE.py [--help]`
prints the module's summary and which command uses it, and exits 0; any
other argument is an error (exit 2)."""
import argparse
import sys


def parser(doc):
    """The argument parser of a command of tools/ whose module docstring is
    its help: the first paragraph the description, the rest the epilog."""
    return argparse.ArgumentParser(description=doc.split("\n\n")[0],
                                   formatter_class=argparse.RawDescriptionHelpFormatter,
                                   epilog=doc.split("\n\n", 1)[1])


def main(doc, use):
    """Call as `if __name__ == "__main__": module_help.main(__doc__, USE)`."""
    print(doc.strip().split("\n\n")[0])
    print("\nA module without a command line of its own: %s" % use)
    if sys.argv[1:] not in ([], ["-h"], ["--help"]):
        print("ERROR: no options (%s)" % " ".join(sys.argv[1:]), file=sys.stderr)
        sys.exit(2)
    sys.exit(0)
