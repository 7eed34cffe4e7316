"""What a run keeps per routine: routine index entries, activations (:class:`Frame`), absent optional parameters and
the ERRNO numbering.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from rapidlint.execution.errors import RapidError
from rapidlint.execution.trace import SourceRef
from rapidlint.syntax import ast


class NotPresent:
    """An optional parameter that was not given: reading or writing it is ERR_NOTPRES."""

    __slots__ = ("name",)

    def __init__(self, name: str):
        self.name = name

    def get(self) -> Any:
        raise RapidError("ERR_NOTPRES", f"optional parameter {self.name} is not present")

    def set(self, value: Any) -> None:
        raise RapidError("ERR_NOTPRES", f"optional parameter {self.name} is not present")


@dataclass(slots=True)
class RoutineInfo:
    routine: ast.Routine
    module_key: str
    path: str


class Frame:
    """One routine activation."""

    __slots__ = ("info", "locals", "call_stack", "in_handler", "current_error", "routine_name", "path",
                 "module_key")

    def __init__(self, info: RoutineInfo | None, module_key: str, path: str, call_stack: tuple[SourceRef, ...]):
        self.info = info
        self.locals: dict[str, Any] = {}
        self.call_stack = call_stack
        self.in_handler = False
        self.current_error: RapidError | None = None
        self.routine_name = info.routine.name.text if info is not None else None
        self.path = path
        self.module_key = module_key


class ErrorNumbers:
    """ERRNO values: the catalog's ERR_ constants get fixed numbers, BookErrNo books user numbers from 1."""

    def __init__(self, catalog: Any):
        self._by_name: dict[str, int] = {}
        self._names: dict[int, str] = {}
        names = sorted(n for n, d in catalog.data.items() if (d.type or "").lower() == "errnum")
        for i, n in enumerate(names):
            self._by_name[n] = 1001 + i
            self._names[1001 + i] = catalog.data[n].name
        self._next_user = 1

    def number(self, name: str) -> int:
        key = name.lower()
        if key not in self._by_name:
            n = 5000 + len(self._by_name)
            self._by_name[key] = n
            self._names[n] = name.upper()
        return self._by_name[key]

    def is_constant(self, name: str) -> bool:
        return name.lower() in self._by_name

    def book(self, name: str) -> int:
        n = self._next_user
        self._next_user += 1
        self._names[n] = name
        return n

    def name_of(self, number: float) -> str:
        return self._names.get(int(number), f"user error {int(number)}")
