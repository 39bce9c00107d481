"""The text summary of a page: stable, rounded, every turtle."""

from __future__ import annotations

from mwturtle import Project
from mwturtle.notebook.summary import number_text, page_summary, vector_text


def project_with(source: str, ticks: int = 0) -> Project:
    project = Project()
    project.run(source, ticks=ticks)
    return project


def test_numbers_in_the_summary() -> None:
    assert [number_text(v) for v in (3.0, 0.5, -1.254, -0.001, 1e-9, 100)] == [
        "3",
        "0.5",
        "-1.25",
        "0",
        "0",
        "100",
    ]
    assert vector_text((0.0, -0.5)) == "[0 -0.5]"


def test_the_summary_lists_every_turtle_and_says_hidden() -> None:
    project = project_with('newturtle "long-name setpos [10.126 -3] seth 45 ht newturtle "b')
    assert page_summary(project.page).splitlines() == [
        "page page1, tick 0",
        "  long-name  pos [10.13 -3]  heading 45  velocity [0 0]  mass 1  hidden",
        "  b          pos [0 0]  heading 0  velocity [0 0]  mass 1",
    ]
    assert page_summary(Project().page).splitlines() == ["page page1, tick 0", "  (no turtles)"]


def test_a_name_that_is_not_printable_stays_on_its_line() -> None:
    project = project_with('newturtle "|a\nb\u001b[31mc| newturtle "|<b>|')
    assert page_summary(project.page).splitlines() == [
        "page page1, tick 0",
        "  a\\u000ab\\u001b[31mc  pos [0 0]  heading 0  velocity [0 0]  mass 1",
        "  <b>                  pos [0 0]  heading 0  velocity [0 0]  mass 1",
    ]
