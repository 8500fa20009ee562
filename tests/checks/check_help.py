"""Every command of tools/ and bench/ (the executable files) answers --help:
exit 0, a description on stdout, nothing run. A new command without one
fails here.

usage: check_help.py ROOT"""
import os
import subprocess
import sys


def main():
    root = sys.argv[1]
    commands = sorted(os.path.join(folder, name)
                      for folder in ("tools", "bench")
                      for name in os.listdir(os.path.join(root, folder))
                      if os.path.isfile(os.path.join(root, folder, name))
                      and os.access(os.path.join(root, folder, name), os.X_OK))
    bad = 0
    for cmd in commands:
        proc = subprocess.run([os.path.join(root, cmd), "--help"], capture_output=True,
                              text=True, timeout=60)
        lines = [line for line in proc.stdout.splitlines() if line.strip()]
        ok = proc.returncode == 0 and len(lines) >= 2
        print("%s %s: exit %d, %d lines of help" % ("ok  " if ok else "FAIL", cmd,
                                                   proc.returncode, len(lines)))
        bad += not ok
    assert len(commands) >= 10, "found only %d commands" % len(commands)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
