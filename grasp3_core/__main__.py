"""``python -m grasp3_core`` runs the ``grasp3`` command line."""

import sys

from .cli import main

if __name__ == '__main__':
    sys.exit(main())
