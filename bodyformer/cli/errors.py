"""The CLI's own error: a mistake the user can fix, printed by `bodyformer` as one line (exit 2)."""
from __future__ import annotations


class CommandError(Exception):
    """The message says what to fix; `bodyformer.cli.main` prefixes the command's name."""
