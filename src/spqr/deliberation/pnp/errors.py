"""Errors of the Petri Net Plans library; each names the file, line and element it is about."""

from __future__ import annotations


class PNPError(Exception):
    """Base class of every error raised by `spqr.deliberation.pnp`."""


class LocatedError(PNPError):
    """An error about one element of a plan file: `plan.pnml line 42: transition t3: ...`."""

    def __init__(self, message: str, file: str | None = None, line: int | None = None,
                 element: str | None = None) -> None:
        self.message, self.file, self.line, self.element = message, file, line, element
        super().__init__(self._render())

    def _render(self) -> str:
        where = [part for part in (self.file, f"line {self.line}" if self.line else None) if part]
        prefix = " ".join(where)
        if self.element:
            prefix = f"{prefix}: {self.element}" if prefix else self.element
        return f"{prefix}: {self.message}" if prefix else self.message

    def located(self, file: str | None = None, line: int | None = None,
                element: str | None = None) -> LocatedError:
        """The same error with missing location fields filled in (outer callers know more)."""
        return type(self)(self.message, self.file or file, self.line or line,
                          self.element or element)


class GuardSyntaxError(LocatedError):
    """A guard `[...]` that does not follow the prefix grammar."""


class LabelError(LocatedError):
    """A place or transition label that does not follow the PNP label grammar."""


class PNMLError(LocatedError):
    """A PNML file that cannot be read as a plan (not XML, wrong root, dangling ids, ...)."""


class PlanError(LocatedError):
    """A net that is read fine but cannot be executed (unresolvable `start`, unknown action)."""


class PlanLanguageError(LocatedError):
    """A syntax error in the textual plan language."""


class LogError(LocatedError):
    """An execution log that is not a readable spqr-pnp-log JSON Lines file."""
