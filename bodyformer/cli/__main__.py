import sys

from bodyformer.cli import main

sys.exit(main())
