"""Messages of a lamsa context and the exception bad input raises."""
from dataclasses import dataclass
from typing import Optional


@dataclass(frozen=True)
class Message:
    """One message of liblamsa: an error or a warning, where (file, 1-based
    line and column; None / 0 when unknown) and its text alone."""
    severity: str  # "error" or "warning"
    file: Optional[str]
    line: int
    column: int
    text: str

    def __str__(self):
        where = ""
        if self.file:
            where = self.file + (f":{self.line}:{self.column}" if self.line else "") + ": "
        return f"{where}{self.severity}: {self.text}"


class ModelError(Exception):
    """Bad input: a model file or YAML text that does not load, an unknown
    or out-of-range parameter, an unknown component.  ``.file``, ``.line``,
    ``.column`` and ``.message`` are those of the first error (``.file``
    None and ``.line`` 0 when it has no position); ``.messages`` holds every
    message (errors and warnings) as lamsa.Message."""

    def __init__(self, messages, fallback="lamsa: the call failed"):
        self.messages = list(messages)
        errors = [m for m in self.messages if m.severity == "error"]
        first = errors[0] if errors else Message("error", None, 0, 0, fallback)
        self.file, self.line, self.column = first.file, first.line, first.column
        self.message = first.text
        super().__init__("\n".join(str(m) for m in (errors or [first])))
