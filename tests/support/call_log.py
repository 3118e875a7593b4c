"""Solver inputs that log their calls, to check the order in which a solver makes them."""

from __future__ import annotations

from typing import Callable


def logged(constraints: Callable, jacobians: Callable) -> tuple[list[str], Callable, Callable]:
    """``constraints`` and ``jacobians`` wrapped to append "evaluation" or "jacobian" to a list of calls."""
    calls: list[str] = []

    def logged_constraints(x):
        calls.append("evaluation")
        return constraints(x)

    def logged_jacobians(x):
        calls.append("jacobian")
        return jacobians(x)

    return calls, logged_constraints, logged_jacobians
