"""Primitive families are found, not listed: every module of `runtime/primitives/` and of
`world/vocabulary/` is loaded, in a fixed order; the scheduler needs none of them."""

from __future__ import annotations

import importlib
import subprocess
import sys
from pathlib import Path
from types import ModuleType

import pytest

from mwturtle.runtime import primitives
from mwturtle.runtime.primitives import Primitive, all_primitives, load_families
from mwturtle.world import vocabulary
from mwturtle.world.vocabulary import world_primitives


def family_files(package: ModuleType) -> set[str]:
    directory = Path(str(package.__file__)).parent
    return {path.stem for path in directory.glob("*.py") if not path.stem.startswith("_")}


@pytest.mark.parametrize(
    ("package", "table"), [(primitives, all_primitives), (vocabulary, world_primitives)]
)
def test_every_module_of_the_package_is_a_family_in_the_table(package, table) -> None:
    families = {entry.function.__module__.rpartition(".")[2] for entry in table().values()}
    assert families == family_files(package)


@pytest.mark.parametrize("table", [all_primitives, world_primitives])
def test_the_table_is_in_family_order(table) -> None:
    modules = [entry.function.__module__ for entry in table().values()]
    assert modules == sorted(modules)


def write_family(directory: Path, name: str, primitive_name: str) -> None:
    (directory / f"{name}.py").write_text(
        "from mwturtle.runtime.primitives import primitive\n"
        "from . import TABLE\n"
        f"@primitive({primitive_name!r}, arity=(0, 0, 0), table=TABLE)\n"
        f"def {name}():\n"
        f"    return {primitive_name!r}\n",
        encoding="utf-8",
    )


def test_a_new_family_module_is_found(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    package = tmp_path / "families_here"
    package.mkdir()
    (package / "__init__.py").write_text(
        "from mwturtle.runtime.primitives import Primitive\n"
        "TABLE: dict[str, Primitive] = {}\n",
        encoding="utf-8",
    )
    write_family(package, "zeta", "last")
    write_family(package, "alpha", "first")
    (package / "_private.py").write_text("raise ImportError('not a family')\n", encoding="utf-8")
    monkeypatch.syspath_prepend(str(tmp_path))
    module = importlib.import_module("families_here")
    table: dict[str, Primitive] = module.TABLE

    def load() -> list[str]:
        return list(load_families("families_here", module.__path__, table))

    assert load() == ["first", "last"]
    write_family(package, "middle", "between")  # a file added later, named nowhere
    importlib.invalidate_caches()
    assert load() == ["first", "between", "last"]
    assert table["between"].function() == "between"
    for name in [name for name in sys.modules if name.startswith("families_here")]:
        del sys.modules[name]


def test_two_families_cannot_give_one_name() -> None:
    table: dict[str, Primitive] = {}

    def make(module: str) -> None:
        def function() -> None: ...

        function.__module__ = module
        primitives.primitive("twice", arity=(0, 0, 0), table=table)(function)

    make("one_family")
    make("one_family")  # the same family again (a module imported twice) is no clash
    with pytest.raises(ValueError, match="twice is a primitive of one_family already"):
        make("other_family")


def test_the_scheduler_and_the_interpreter_load_no_family() -> None:
    code = (
        "import sys\n"
        "import mwturtle.runtime.scheduler, mwturtle.runtime.interpreter\n"
        "print('\\n'.join(m for m in sys.modules if m.startswith('mwturtle.runtime.primitives.')))"
    )
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    )
    assert result.stdout.split() == []
