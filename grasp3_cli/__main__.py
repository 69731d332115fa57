"""``python -m grasp3_core`` runs the ``grasp3`` command line."""

import sys

from .main import main

if __name__ == '__main__':
    sys.exit(main())
