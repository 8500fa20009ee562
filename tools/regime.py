#!/usr/bin/python3
# the command of python/granwave/regime.py, whose docstring is its --help
import os, sys; sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "python"))
from granwave import cli  # noqa: E402
cli.command("regime")
