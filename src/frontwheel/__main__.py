"""``python -m frontwheel``: the command line (``frontwheel sweep ...``)."""
import sys

from frontwheel.cli import main

sys.exit(main())
