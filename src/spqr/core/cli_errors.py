"""One decorator for every `spqr` command: a user-facing error is one line, exit code 2."""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import Any, TypeVar

import typer
from rich.console import Console
from rich.markup import escape

from spqr.core.errors import SpqrError

F = TypeVar("F", bound=Callable[..., Any])


def user_errors(fn: F) -> F:
    """spqr errors and unreadable or unwritable paths -> one line on stderr, exit code 2,
    no traceback."""

    @functools.wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return fn(*args, **kwargs)
        except (SpqrError, OSError) as err:
            Console(stderr=True).print(f"[red]error:[/red] {escape(str(err))}", highlight=False,
                                       soft_wrap=True)
            raise typer.Exit(2) from None

    return wrapper  # type: ignore[return-value]
