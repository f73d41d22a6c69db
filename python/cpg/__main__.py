"""``python -m cpg``: see cpg.cli."""
import sys

from cpg.cli import main

sys.exit(main())
