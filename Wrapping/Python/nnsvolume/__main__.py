"""``python3 -m nnsvolume`` runs the command line (see :mod:`nnsvolume.cli`)."""
import sys

from nnsvolume.cli import main

sys.exit(main())
