"""Every cache and log outside the recording has a bound: compiled lists, source maps, list
sources, process errors, printed output."""

from __future__ import annotations

import gc

from mwturtle import Project
from mwturtle.language.sourcemap import _SOURCE_MAPS
from mwturtle.runtime.caches import RECENT_LISTS, RecentCache
from mwturtle.runtime.scheduler import KEPT_ERRORS

DISTINCT = 10_000


def source_maps() -> int:
    gc.collect()
    return len(_SOURCE_MAPS)


def test_a_recent_cache_keeps_what_is_used_and_forgets_the_rest() -> None:
    cache: RecentCache[int, str] = RecentCache(size=4)
    cache.put(0, "hot")
    for key in range(1, 100):
        cache.put(key, str(key))
        assert cache.get(0) == "hot"  # used all along: it stays
        assert len(cache) <= 8
    assert cache.get(1) is None and 1 not in cache
    assert cache.forgotten > 80


def test_ten_thousand_distinct_run_lists_leave_the_caches_at_their_bound() -> None:
    project = Project()
    project.run('newturtle "t make "k 0')
    interpreter = project.interpreter
    project.run('repeat 20 [make "k :k + 1 run (list "fd :k "repeat 1 [rt 90])]')
    maps_before, sources_before = source_maps(), len(interpreter.namespace["_list_sources"])
    project.run(f'repeat {DISTINCT} [make "k :k + 1 run (list "fd :k "repeat 1 [rt 90])]')
    assert project.run("print :k") == f"{DISTINCT + 20}\n"
    assert len(interpreter._compiled_lists) <= 2 * RECENT_LISTS
    # the table by value (two halves) and the one by identity (one more half)
    assert source_maps() <= maps_before + 3 * RECENT_LISTS
    assert len(interpreter.namespace["_list_sources"]) == sources_before


def test_ten_thousand_cells_keep_no_source_map() -> None:
    project = Project()
    project.run("make \"total 0")
    before = source_maps()
    for index in range(DISTINCT):
        project.run(f'make "total :total + {index}')
    assert project.run("print :total") == f"{sum(range(DISTINCT))}\n"
    assert source_maps() <= before + 1


def test_a_project_let_go_takes_its_source_maps_with_it() -> None:
    before = source_maps()
    project = Project()
    project.run("to f :n\noutput :n + 1\nend\nprint f 1")
    assert source_maps() > before
    del project
    assert source_maps() == before


def test_process_errors_are_kept_up_to_a_bound_and_counted_beyond() -> None:
    project = Project()
    # Each launch runs from the next tick on: one error at each of ticks 2 to 151.
    printed = project.run('forever [launch [fd "x]]', ticks=KEPT_ERRORS + 51)
    assert printed.count("fd doesn't like x as input") == KEPT_ERRORS + 50
    scheduler = project.page.scheduler
    assert len(scheduler.errors) == KEPT_ERRORS
    assert scheduler.errors_dropped == 50
    assert scheduler.errors[-1].tick == KEPT_ERRORS + 51
    assert scheduler.errors[0].error.__traceback__ is None  # no frames kept with it
    assert project.run("print 1") == "1\n"


def test_streamed_output_is_not_kept_as_well() -> None:
    project = Project()
    streamed: list[str] = []
    project.interpreter.on_output = streamed.append
    assert project.run('forever [print ticks]', ticks=1000) == ""
    assert streamed[-1] == "1000\n" and len(streamed) == 1000
    assert project.interpreter._output == []
    project.interpreter.on_output = None
    assert project.run("print 2") == "2\n"


def test_live_chunks_of_ticks_are_one_entry_of_the_log() -> None:
    project = Project()
    project.run('newturtle "t pd forever [fd 1 rt 1]')
    for _ in range(100):
        project.run("", ticks=6)
    assert [(entry.source != "", entry.ticks_run) for entry in project.log] == [
        (True, 0), (False, 600)
    ]
    pose = project.page.turtles["t"].page_pose()
    project.recompute()
    assert project.page.tick == 600
    assert project.page.turtles["t"].page_pose() == pose
