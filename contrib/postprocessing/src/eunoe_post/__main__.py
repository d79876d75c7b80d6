"""python -m eunoe_post: the eunoe-post command."""

import sys

from .cli import main

sys.exit(main())
