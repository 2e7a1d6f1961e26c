"""``python -m ftsizing.cli``: the ``ftsizing`` command."""

import sys

from ftsizing.cli.main import main

sys.exit(main())
