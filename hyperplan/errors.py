"""Errors that are the user's to fix.

Every mistake a user can make (a bad file, an unknown field, a value out of
range) raises :class:`UserError`. The CLI prints its message as one line and
exits with status 2; anything else is a bug and keeps its traceback.
"""

from __future__ import annotations


class UserError(Exception):
    """A mistake in the user's input, reported as one line.

    ``where`` names the file (and, when known, the field) so the message
    reads ``<file>: <field>: <what was wrong, what was expected>``.
    """

    def __init__(self, message: str, *, file: str | None = None, field: str | None = None):
        self.file = file
        self.field = field
        self.detail = message
        parts = [p for p in (file, field) if p]
        super().__init__(": ".join([*parts, message]))
