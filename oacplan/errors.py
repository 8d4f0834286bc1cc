"""The one error type for bad user input, and how it is shown.

Every user-facing error names the file, the line (and column where known), the field
and what was expected.  The CLI prints :func:`str` of it on one line and exits 2.
"""

from __future__ import annotations


class InputError(Exception):
    """Bad input in a user's file or argument.

    Parameters
    ----------
    message : str
        What is wrong and what was expected, e.g. ``"expected a list of facts"``.
    file : str, optional
        The file the input came from.
    line, column : int, optional
        1-based position in the file.
    field : str, optional
        The field (YAML key path, PDDL construct, argument name) that is wrong.
    """

    def __init__(self, message: str, *, file: str | None = None, line: int | None = None,
                 column: int | None = None, field: str | None = None):
        self.message = message
        self.file = file
        self.line = line
        self.column = column
        self.field = field
        super().__init__(str(self))

    def __str__(self) -> str:
        where = ""
        if self.file is not None:
            where = str(self.file)
            if self.line is not None:
                where += f":{self.line}"
                if self.column is not None:
                    where += f":{self.column}"
            where += ": "
        field = f"{self.field}: " if self.field else ""
        return f"{where}{field}{self.message}".replace("\n", " ")
