"""``python -m ttbi_excel.excel.template [OUT.xlsx]``: write the template."""

import sys

from ttbi_excel.excel.template.build import main

sys.exit(main())
