"""``python -m uavdsl``: the same command line as the ``uavdsl`` script."""

from uavdsl.cli import main

main()
