"""The one diagnostic model. Every rule's finding, every output format and the correction prompt use it.

Rules never build a :class:`Diagnostic` themselves: they yield :class:`Violation` objects (message, span, hint,
optional fix) and the engine stamps the rule's code, name, tier and severity on them, so no rule can invent a code.
"""

from __future__ import annotations

import re
from enum import Enum
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator

CODE_PATTERN = re.compile(r"^[A-Z]{1,6}\d{3}$")
NAME_PATTERN = re.compile(r"^[a-z][a-z0-9]*(-[a-z0-9]+)*$")

JSON_FORMAT_VERSION = "1.1"


class Severity(str, Enum):
    error = "error"
    warning = "warning"
    info = "info"
    hint = "hint"

    @property
    def rank(self) -> int:
        return _SEVERITY_RANK[self]


_SEVERITY_RANK = {Severity.hint: 0, Severity.info: 1, Severity.warning: 2, Severity.error: 3}


class Tier(str, Enum):
    """Ordered analysis tiers; ``meta`` holds the engine's own findings (skipped rules, unused suppressions)."""

    meta = "meta"
    structural = "structural"
    semantic = "semantic"
    execution = "execution"

    @property
    def order(self) -> int:
        return _TIER_ORDER[self]


_TIER_ORDER = {Tier.meta: 0, Tier.structural: 1, Tier.semantic: 2, Tier.execution: 3}


class _Model(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


class Location(_Model):
    """A span in a file; lines and columns are 1-based, ``end_column`` points just past the last character."""

    path: str
    line: int = Field(ge=1)
    column: int = Field(ge=1)
    end_line: int = Field(ge=1)
    end_column: int = Field(ge=1)


class Edit(_Model):
    """Replace the characters ``[start, end)`` of the decoded text with ``content``."""

    start: int = Field(ge=0)
    end: int = Field(ge=0)
    content: str
    location: Location | None = None


class Fix(_Model):
    message: str
    applicability: Literal["safe", "unsafe"] = "safe"
    edits: tuple[Edit, ...]


class Related(_Model):
    message: str
    location: Location


class Diagnostic(_Model):
    code: str
    name: str
    severity: Severity
    tier: Tier
    message: str
    hint: str | None = None
    location: Location
    routine: str | None = None
    fix: Fix | None = None
    related: tuple[Related, ...] = ()

    @field_validator("code")
    @classmethod
    def _code_shape(cls, v: str) -> str:
        if not CODE_PATTERN.match(v):
            raise ValueError(f"rule code {v!r} must be a prefix of capitals and three digits, e.g. RL101")
        return v

    def sort_key(self) -> tuple:
        loc = self.location
        return (loc.path, loc.line, loc.column, self.tier.order, self.code, self.message)

    def to_json(self) -> dict:
        """The JSON contract of ``--output-format json`` (one diagnostic)."""
        return self.model_dump(mode="json")


def severity_at_least(sev: Severity, threshold: Severity) -> bool:
    return sev.rank >= threshold.rank
