import sys

from afnav.cli import main

sys.exit(main())
