"""What the modules of tools/ say when run directly: they have no command
line of their own (tools/paper, tools/packings, tools/front.py and
tools/gaps.py are the command lines). `python3 tools/MODULE.py [--help]`
prints the module's summary and which command uses it, and exits 0; any
other argument is an error (exit 2)."""
import sys


def main(doc, use):
    """Call as `if __name__ == "__main__": module_help.main(__doc__, USE)`."""
    print(doc.strip().split("\n\n")[0])
    print("\nA module without a command line of its own: %s" % use)
    if sys.argv[1:] not in ([], ["-h"], ["--help"]):
        print("ERROR: no options (%s)" % " ".join(sys.argv[1:]), file=sys.stderr)
        sys.exit(2)
    sys.exit(0)
