"""``python -m skinage.cli``: the ``skinage`` command (where the console script is not on the PATH)."""

from skinage.cli import run

run()
