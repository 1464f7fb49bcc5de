"""Errors and warnings as data (the solver never raises for bad user input)."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Problem:
    """One thing the user must know about a solve.

    ``code`` is stable and machine-readable (e.g. ``"focal_imaginary"``); ``message`` is a
    plain-language sentence for the user; ``where`` names the input concerned (an axis, a
    point id, a field) when there is one.
    """

    code: str
    message: str
    where: str | None = None
    severity: str = "error"  # "error" | "warning"

    def as_dict(self) -> dict[str, str | None]:
        return {
            "code": self.code,
            "message": self.message,
            "where": self.where,
            "severity": self.severity,
        }


class GeometryError(Exception):
    """Raised inside the core for degenerate geometry; solvers turn it into a Problem."""

    def __init__(self, code: str, message: str, where: str | None = None):
        super().__init__(message)
        self.problem = Problem(code, message, where, "error")


@dataclass
class Problems:
    """Collects errors and warnings while a solve runs."""

    items: list[Problem] = field(default_factory=list)

    def add(self, problem: Problem) -> None:
        """Record ``problem`` once: a stage re-run (e.g. without a point that failed)
        meets the same problems again."""
        if problem not in self.items:
            self.items.append(problem)

    def error(self, code: str, message: str, where: str | None = None) -> None:
        self.add(Problem(code, message, where, "error"))

    def warn(self, code: str, message: str, where: str | None = None) -> None:
        self.add(Problem(code, message, where, "warning"))

    @property
    def errors(self) -> list[Problem]:
        return [p for p in self.items if p.severity == "error"]

    @property
    def warnings(self) -> list[Problem]:
        return [p for p in self.items if p.severity == "warning"]
