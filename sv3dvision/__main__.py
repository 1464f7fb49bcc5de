"""``python -m sv3dvision`` is the ``sv3dvision`` command."""

import sys

from sv3dvision.cli import main

sys.exit(main())
