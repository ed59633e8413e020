"""``python -m mjship``: the same command line as ``mjship``."""
import sys

from mjship.cli import main

sys.exit(main())
