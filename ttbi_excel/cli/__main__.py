"""``python -m ttbi_excel.cli``: the ``ttbi`` command."""

import sys

from ttbi_excel.cli.main import main

sys.exit(main())
