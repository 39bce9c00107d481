"""The ports are typed: no signature or attribute annotates the runtime, the interpreter, the
world or a page as `Any`, so mypy (tests/test_typing.py) checks every back-reference between
the stages (runtime/ports.py, world/ports.py)."""

from __future__ import annotations

import ast
from collections.abc import Iterator
from pathlib import Path

from mwturtle import Project
from mwturtle.runtime.interpreter import Interpreter
from mwturtle.world.world import World

PACKAGE = Path(__file__).resolve().parent.parent / "mwturtle"
PORT_NAMES = {"runtime", "interpreter", "world", "page"}


def is_port(name: str) -> bool:
    return name in PORT_NAMES or name.rpartition("_")[2] in {"runtime", "world"}


def annotated_ports(tree: ast.AST) -> Iterator[tuple[str, int, ast.expr]]:
    """Every annotation of a parameter or an attribute named as a port."""
    for node in ast.walk(tree):
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
            if node.returns is not None and is_port(node.name.lstrip("_")):
                yield f"{node.name}()", node.lineno, node.returns  # `def _world(...) -> World`
            arguments = node.args
            for argument in [*arguments.posonlyargs, *arguments.args, *arguments.kwonlyargs]:
                if argument.annotation is not None and is_port(argument.arg):
                    yield argument.arg, argument.lineno, argument.annotation
        elif isinstance(node, ast.AnnAssign):
            target = node.target
            name = target.attr if isinstance(target, ast.Attribute) else getattr(target, "id", "")
            if is_port(name):
                yield name, node.lineno, node.annotation


def mentions_any(annotation: ast.expr) -> bool:
    text = ast.unparse(annotation).strip("'\"")
    return any(part.strip() in ("Any", "typing.Any") for part in text.replace("|", ",").split(","))


def test_no_port_is_annotated_any() -> None:
    found = []
    checked = 0
    for path in sorted(PACKAGE.rglob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for name, line, annotation in annotated_ports(tree):
            checked += 1
            if mentions_any(annotation):
                where = f"{path.relative_to(PACKAGE)}:{line}"
                found.append(f"{where} {name}: {ast.unparse(annotation)}")
    assert found == []
    assert checked > 100  # the primitives' `runtime` parameters among them


def test_the_check_sees_an_any() -> None:
    tree = ast.parse(
        "def f(runtime: Any, x: Any) -> None: ...\n"
        "def _world(x: Any) -> Any: ...\n"
        "class C:\n    world: Any | None\n"
    )
    assert sorted((name, mentions_any(note)) for name, _, note in annotated_ports(tree)) == [
        ("_world()", True),
        ("runtime", True),
        ("world", True),
    ]


def test_the_world_is_given_at_construction() -> None:
    project = Project()
    assert isinstance(project.world, World)
    assert project.interpreter.world is project.world
    assert project.world.runtime is project.interpreter
    assert Interpreter().world is None  # plain Logo: no pages
