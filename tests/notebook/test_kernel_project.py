"""`mwturtle.notebook.project()`: a Python cell reaches the project of the `%%logo` cells."""

from __future__ import annotations

import pytest
from IPython.core.interactiveshell import InteractiveShell

from mwturtle.notebook import project


def test_a_python_cell_sees_what_a_logo_cell_did(shell: InteractiveShell) -> None:
    shell.run_cell('%%logo --quiet --ticks 90\nnewturtle "gray pd\ngray, forever [fd 1]')
    assert project().page.tick == 90
    assert project().page.turtles["gray"].page_pose().y == pytest.approx(90)


def test_named_projects_are_apart(shell: InteractiveShell) -> None:
    shell.run_cell('%%logo --quiet --project other\nnewturtle "alone')
    assert list(project("other").page.turtles) == ["alone"]
    assert "alone" not in project().page.turtles


def test_without_the_extension_it_says_what_to_do(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr("IPython.get_ipython", lambda: None)
    with pytest.raises(RuntimeError, match="load_ext mwturtle"):
        project()
