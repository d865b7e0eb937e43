"""`python -m odin_fmu ...` is the `odin-fmu` command."""

import sys

from .cli import main

sys.exit(main())
