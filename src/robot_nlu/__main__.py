import sys

from robot_nlu.cli import main

sys.exit(main())
