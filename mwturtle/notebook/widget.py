"""The page widget: one anywidget (`js/widget.js` is its front end) that draws a page's
recording in the browser, with its own controls: play, timeline, zoom, the observer, and
the initial velocity and mass of a turtle. The observer selector and the initial values are
declared as data (`controls`, built by `notebook/controls.py`); the playhead is the `tick`
trait, which the browser writes and Python may set to seek.

**A cell's figure is its own.** A widget is made when a cell ends and keeps what the page
was then: its recording up to that tick (`snapshot`, bytes), the tick (`shown_tick`), the
observer, the text summary and the PNG. Later cells (a `transfix`, more ticks, a `clean`,
a reset, a recomputation) change none of them. The view opens on that state; played past
its end on a live page, it goes on with the shared page (the kernel computes the ticks).

**Its output is two outputs**: the static figure (PNG, the same PNG as HTML, the summary
as text) and then the widget view. Where the widget runs, the figure's own style rule
hides the static one; where it cannot (a saved notebook reopened, nbconvert, GitHub), the
PNG stays and the rule hides the widget's "loading" or "model not found" text. See
docs/notebook.md, "Pictures that last".
"""

from __future__ import annotations

import base64
import html
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

import anywidget
import traitlets

from ..project import Project
from ..recording import Recording
from ..views.png import render_png
from ..world.interface import interface_of
from ..world.page import Page
from ..world.running import goes_on, listens
from .assets import js_bundle
from .controls import page_controls
from .frontends import options, tick_to_show
from .lifecycle import on_screen
from .live import LiveLog, ending, take_input
from .messages import (
    ButtonPress,
    ExportRequest,
    InitialChange,
    InputBatch,
    Message,
    MessageError,
    ProjectLink,
    Request,
    SliderMove,
    ViewChange,
    error_message,
    link_for,
    parse,
)
from .serialization import chunk_message
from .summary import page_summary

if TYPE_CHECKING:
    from .export import Shown

PAGE_LABEL = "page"
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"

# The static figure's style: while the widget view after it is live, hide the static one;
# while it is not (JupyterLab's "Loading widget..." or "Error displaying widget: model not
# found", an exported page with no widget code), hide the view's output. Scoped to our
# figures; no nested :has(), which CSS does not allow.
STATIC_STYLE = (
    ".jp-OutputArea-child:has(.mwturtle-static):has(+ .jp-OutputArea-child .mwturtle-page)"
    "{display:none}"
    ".jp-OutputArea-child:has(.mwturtle-static) + .jp-OutputArea-child:not(:has(.mwturtle-page))"
    "{display:none}"
)


def observer_choices(page: Page) -> tuple[list[str], list[int]]:
    """Give the labels and turtle numbers the observer selector offers (-1: the page)."""
    turtles = list(page.turtles.values())
    return [PAGE_LABEL, *(turtle.name for turtle in turtles)], [-1, *(t.index for t in turtles)]


def png_size(png: bytes) -> tuple[int, int]:
    """Give a PNG's width and height, read from its header (IHDR)."""
    return int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")


def static_bundle(png: bytes, summary: str, width: int, height: int) -> dict[str, str]:
    """Give the static figure's output: the PNG, the same as an <img>, and the summary."""
    encoded = base64.b64encode(png).decode("ascii")
    image = (
        f'<img class="mwturtle-static" width="{width}" height="{height}" '
        f'alt="{html.escape(summary.splitlines()[0])}" src="data:image/png;base64,{encoded}">'
    )
    return {
        "text/html": f"<style>{STATIC_STYLE}</style>{image}",
        "image/png": encoded,
        "text/plain": summary,
    }


class PageWidget(anywidget.AnyWidget):
    """A page of a project as a cell left it, played in the browser. The synced traits are
    view state the browser reads (`js/widget.js` lists the same names in TRAITS); the others
    are Python's, and the `controls` the browser draws are made from them."""

    _esm = js_bundle()

    # The page shown, and the pages the page selector offers.
    page = traitlets.Unicode("").tag(sync=True)
    pages = traitlets.List(traitlets.Unicode()).tag(sync=True)
    # The canvas size in CSS pixels (the PNG's in pixels), and whether the view opens scaled
    # to what is drawn (as the PNG's `fit`; the fit button does it again).
    width = traitlets.Int(640).tag(sync=True)
    height = traitlets.Int(480).tag(sync=True)
    fit = traitlets.Bool(False).tag(sync=True)
    # Ticks per second while playing; 0 is as fast as possible.
    speed = traitlets.Float(60.0).tag(sync=True)
    # The observer: a position in `observer_turtles` (turtle numbers, -1 the page);
    # `observer_labels` names them. The selector is a control (when `observer_inline`).
    observer_choice = traitlets.Int(0, allow_none=True).tag(sync=True)
    observer_turtles = traitlets.List(traitlets.Int(), [-1]).tag(sync=True)
    observer_labels = traitlets.List(traitlets.Unicode(), [PAGE_LABEL])
    observer_inline = traitlets.Bool(True)
    # The controls the browser draws besides its own (notebook/controls.py): made from
    # `observer_labels`, `observer_inline` and `initial` whenever they change.
    controls = traitlets.List(traitlets.Dict()).tag(sync=True)
    # Changes when this widget's slider recomputed the run: the browser drops what it holds.
    generation = traitlets.Int(0).tag(sync=True)
    # The cell's recording (Recording.to_bytes), the tick it shows (where it ended, or the
    # magic's `--tick`), and whether the page's processes were alive then (play at the end
    # asks the kernel for more).
    snapshot = traitlets.Bytes(b"").tag(sync=True)
    shown_tick = traitlets.Int(0).tag(sync=True)
    live = traitlets.Bool(False).tag(sync=True)
    # Why a run that does not go on ended ("nothing moves after tick 346"; "" if it goes
    # on), and whether the page listens to keys, the pointer and clicks (notebook/live.py).
    ending = traitlets.Unicode("").tag(sync=True)
    listens = traitlets.Bool(False).tag(sync=True)
    # The playhead: the tick the views show. The browser writes it at most every 100 ms
    # while playing and exactly when play stops, a step, a reset or the timeline moves it;
    # set from Python, it moves the views there (a live view asks the kernel for the ticks).
    # It is one number: a saved notebook's widget state does not grow as it plays.
    tick = traitlets.Int(0).tag(sync=True)
    # The sliders: each turtle's velocity and mass at the clock's zero ({} hides them).
    initial = traitlets.Dict()
    # The page's sliders, buttons and text boxes made in Logo, as its cell left them.
    interface = traitlets.Dict()

    def __init__(
        self,
        project: Project,
        *,
        page: str | None = None,
        observer: str | None = None,
        width: int = 640,
        height: int = 480,
        speed: float = 60.0,
        fit: bool = False,
        tick: int | None = None,
    ) -> None:
        page_name = page or project.world.page.name
        if page_name not in project.world.pages:
            raise ValueError(f"there is no page named {page_name}")
        shown = project.world.pages[page_name]
        labels, numbers = observer_choices(shown)
        if observer is None:
            wanted = shown.recording.observer_at()  # the cell's transfix, if any
        elif observer.lower() == PAGE_LABEL:
            wanted = None
        elif observer.lower() in shown.turtles:
            wanted = shown.turtles[observer.lower()].index
        else:
            raise ValueError(f"there is no turtle named {observer} to look from")
        tick_to_show(shown.recording, tick)  # a tick it does not hold is a ValueError
        self._asked_tick = tick
        self.project = project
        self.link: ProjectLink = link_for(project)
        super().__init__(
            page=page_name,
            pages=list(project.world.pages),
            width=width,
            height=height,
            fit=fit,
            speed=speed,
            observer_choice=numbers.index(wanted) if wanted in numbers else 0,
            observer_turtles=numbers,
            observer_labels=labels,
            **self._snapshot_traits(shown),  # so the widget opens with all it shows
        )
        self._make_controls()
        self._views = 0
        self._keep(shown)
        self.sent_messages = 0  # chunks sent, for the tests
        self.live_log = LiveLog()  # the browser's messages and the answers (notebook/live.py)
        self.on_msg(self._on_message)
        self.observe(self._page_switched, "page")

    def _snapshot_traits(self, shown: Page) -> dict[str, Any]:
        """Give the traits that hold what the page is now, for the view."""
        recording = shown.recording
        at = recording.last_tick
        if self._asked_tick is not None:  # within what a recomputed run holds
            at = max(recording.horizon, min(self._asked_tick, at))
        return {
            "snapshot": recording.to_bytes(0),
            "shown_tick": at,
            "tick": at,
            "live": goes_on(shown),
            "ending": ending(self.project, shown),
            "listens": listens(shown),
            "initial": self._initial_values(shown),
            "interface": self._interface_of(shown),
            "generation": self.link.generation,
        }

    def _keep(self, shown: Page) -> None:
        """Hold what the page is now for Python: its world, summary and recording."""
        self._world = self.project.world
        self._recording: Recording | None = None
        observer = self._name_of(self.observer, shown)
        asked = None if self._asked_tick is None else self.shown_tick  # --tick's, if any
        self._summary = page_summary(shown, observer, asked, ending(self.project, shown))

    def _take_snapshot(self, shown: Page) -> None:
        """Hold what the page is now (after a recomputation): the view's data and ours."""
        with self.hold_sync():
            for name, value in self._snapshot_traits(shown).items():
                setattr(self, name, value)
        self._keep(shown)

    @traitlets.observe("observer_labels", "observer_inline", "initial", "interface")
    def _make_controls(self, _change: Any = None) -> None:
        self.controls = page_controls(
            self.observer_labels, self.observer_inline, self.initial, self.interface
        )

    @traitlets.validate("tick")
    def _tick_from_0(self, proposal: Any) -> int:
        if proposal["value"] < 0:
            raise traitlets.TraitError(f"tick must be 0 or more, not {proposal['value']}")
        return int(proposal["value"])

    def _initial_values(self, shown: Page) -> dict[str, dict[str, Any]]:
        if shown is not self.project.world.page:
            return {}  # the sliders recompute the current page
        values = {}
        for name, state in self.project.initial_state().items():
            vx, vy = (float(value) for value in state.get("velocity", (0.0, 0.0)))
            values[name] = {"velocity": [vx, vy], "mass": float(state.get("mass", 1.0))}
        return values

    def _interface_of(self, shown: Page) -> dict[str, list[dict[str, Any]]]:
        made = interface_of(self.project.world).of_page(shown.name)
        return {
            "sliders": [slider.spec() for slider in made["sliders"]],
            "buttons": [{"name": b.name, "mode": b.mode} for b in made["buttons"]],
            "texts": [{"name": t.name, "box": t.number, "text": t.text} for t in made["texts"]],
        }

    # --- what it shows ---------------------------------------------------------------------

    @property
    def recording(self) -> Recording:
        """The recording this widget shows: the page as its cell (or its slider) left it."""
        if self._recording is None:
            self._recording = Recording.from_bytes(self.snapshot)
        return self._recording

    @property
    def observer(self) -> int | None:
        """The turtle number the page is seen from, or None for the page itself."""
        choice = self.observer_choice
        turtles = self.observer_turtles
        if choice is None or not 0 <= choice < len(turtles) or turtles[choice] < 0:
            return None
        return turtles[choice]

    @staticmethod
    def _name_of(observer: int | None, shown: Page) -> str | None:
        return None if observer is None else shown.recording.turtle_names[observer]

    def summary(self) -> str:
        """Give the text summary of the page as its cell left it (page, tick, turtles)."""
        return self._summary

    def png(self) -> bytes:
        """Give a PNG of the page as its cell left it (at `shown_tick`), from the observer
        chosen now, with the panels of its plots under it when it has some."""
        return render_png(
            self.recording,
            self.shown_tick,
            self.observer,
            width=self.width,
            height=self.height,
            fit=self.fit,
        )

    def __repr__(self) -> str:
        first = self._summary.splitlines()[0]
        return f"PageWidget({first})"

    def _repr_mimebundle_(self, **kwargs: Any) -> Any:
        """Give the widget view (the static figure is a separate output: `_ipython_display_`)."""
        bundle = super()._repr_mimebundle_(**kwargs)
        if bundle is None:
            return None
        data = bundle[0] if isinstance(bundle, tuple) else bundle
        return {WIDGET_VIEW: data[WIDGET_VIEW], "text/plain": ""}

    def _ipython_display_(self) -> None:
        """Show the static figure (where it helps, see `frontends`), then the widget."""
        from IPython.display import display  # noqa: PLC0415 - IPython only when shown

        if options.wants_png():
            png = self.png()
            width, height = png_size(png)  # taller than the canvas with plots under it
            bundle = static_bundle(png, self._summary, width, height)
            display(bundle, raw=True)
        display(self._repr_mimebundle_(), raw=True)
        on_screen.shown(self)

    def shown_recording(self, page_name: str) -> tuple[Recording, str] | None:
        """The recording of a page as this widget shows it and why its run ended: the live
        one while the project's run is the one its cell left, else its snapshot (its own
        page's only); None for a page it does not show."""
        world = self.project.world
        if world is self._world and page_name in world.pages:
            page = world.pages[page_name]
            return page.recording, ending(self.project, page)
        if page_name == self.page:
            return self.recording, self.ending
        return None

    def showing(self) -> Shown:
        """What this widget shows now: its page at the tick on screen (the `tick` trait),
        from the observer chosen, at its size (what `export_png(widget)`... export)."""
        from .export import Shown  # noqa: PLC0415 - exports load Pillow's GIF code

        found = self.shown_recording(self.page)
        assert found is not None  # its own page always has one
        recording, why = found
        tick = max(recording.horizon, min(self.tick, recording.last_tick))
        return Shown(recording, self.page, tick, self.observer, self.width, self.height, why)

    def save(self, path: str | Path, **export_options: Any) -> Path:
        """Write the page to `path`: .png, .svg, .gif or .html (see `export.save`)."""
        from .export import HTML_SUFFIXES, save  # noqa: PLC0415 - exports load Pillow's GIF code

        if Path(path).suffix.lower() in HTML_SUFFIXES:
            export_options.setdefault("ending", self.ending)  # the player says why it ended
        return save(self.recording, path, observer=self.observer, **export_options)

    def close(self) -> None:
        """Close the widget and its layout: the browser drops the view."""
        on_screen.forget(self)
        layout = getattr(self, "layout", None)
        super().close()
        if layout is not None:
            layout.close()

    # --- the browser's messages ----------------------------------------------------------

    def handlers(self) -> dict[str, Callable[[Any], None]]:
        """What the widget does with each type of message from the browser (the keys are
        those of `messages.PARSERS`; a test checks both and what the browser sends)."""
        return {
            "request": self._answer,
            "initial": self._recompute,
            "view": self._count_view,
            "input": self._take_input,
            "slider": self._move_slider,
            "button": self._press,
            "export": self._export,
        }

    def _on_message(self, _widget: Any, content: Any, _buffers: list[bytes]) -> None:
        """Answer every message: a chunk, or an error the view shows (never silence)."""
        about = content.get("type") if isinstance(content, dict) else None
        page = self.page
        try:
            with self.live_log.taking(content):
                message: Message = parse(content, self.page)
                page = getattr(message, "page", page)
                self.handlers()[content["type"]](message)  # parse checked the type
        except MessageError as error:
            self.send(error_message(str(error), page, about))
        except Exception as error:  # the view waits for an answer: a failure is one too
            text = f"internal error: {type(error).__name__}: {error}"
            self.send(error_message(text, page, about))

    def _check_world(self) -> None:
        if self.project.world is not self._world:
            raise MessageError(
                "the project was reset or recomputed since this view was made: "
                "it shows the run its cell left (run the cell again to see the new one)"
            )

    def _answer(self, request: Request) -> None:
        self._check_world()
        world = self.project.world
        if request.page not in world.pages:
            raise MessageError(f"there is no page named {request.page}")
        output = ""
        if request.advance:
            output = self.link.advance(request.page, request.from_tick, request.advance)
        self.send_chunk(request.page, request.from_tick, output)

    def send_chunk(self, page_name: str, from_tick: int, output: str = "") -> None:
        """Send the records of a page from `from_tick` on to every view of this widget."""
        page = self.project.world.pages[page_name]
        message = chunk_message(
            page.recording,
            page=page_name,
            generation=self.generation,
            tick_from=from_tick,
            live=goes_on(page),
            errors=self.link.errors(page_name),
        )
        content, buffers = message.content(options.chunk_transport())
        content["ending"] = ending(self.project, page)
        content["listens"] = listens(page)
        if output:
            content["output"] = output
        self.send(content, buffers)
        self.sent_messages += 1
        self.live_log.sent("chunk", tick_from=from_tick, last_tick=page.recording.last_tick)

    def _export(self, request: ExportRequest) -> None:
        """A download button: answer with the file of what the view shows."""
        from .downloads import export_answer  # noqa: PLC0415 - exports load Pillow's GIF code

        self.send(*export_answer(self, request, options.chunk_transport()))

    def _take_input(self, batch: InputBatch) -> None:
        """Keys, the pointer, clicks on a playing page: they act at its next tick."""
        self._check_world()
        take_input(self.project, batch)

    def _count_view(self, change: ViewChange) -> None:
        """Close the widget when the browser took its last view away (output cleared)."""
        opened = change.opened
        self._views = self._views + 1 if opened else max(0, self._views - 1)
        if not opened and self._views == 0:
            self.close()

    def _recompute(self, change: InitialChange) -> None:
        """A slider moved: recompute the run; this widget shows the new one."""
        page_name = self.page
        if self.project.world is not self._world or self.project.world.page.name != page_name:
            raise MessageError("the sliders change the project's current page as its cell left it")
        world = self.project.world
        problem = self.link.recompute(page_name, change)
        shown = self.project.world.pages.get(page_name)
        if self.project.world is not world and shown is not None:
            self._take_snapshot(shown)
        if problem is not None:
            raise MessageError(problem.describe())

    def _move_slider(self, move: SliderMove) -> None:
        """A slider made in Logo moved: a recomputed run (this widget shows the new one), or
        on a live page and a "live slider, the ticks from now on (a chunk)."""
        self._act(lambda page_name: self.link.move_slider(page_name, move))

    def _press(self, press: ButtonPress) -> None:
        """A button made in Logo was clicked: its instructions ran at the tick now."""
        self._act(lambda page_name: self.link.press(page_name, press))

    def _act(self, act: Callable[[str], tuple[str, Any]]) -> None:
        """Run a control's action on the project as this widget's cell left it; answer with
        the new snapshot (a recomputation) or the chunk from the tick it acted at."""
        page_name = self.page
        world = self.project.world
        if world is not self._world or page_name not in world.pages:
            raise MessageError(
                "the project was reset or recomputed since this view was made: "
                "its controls act on the run its cell left (run the cell again)"
            )
        from_tick = world.pages[page_name].recording.last_tick
        logged = len(self.project.log)
        printed, problem = act(page_name)
        shown = self.project.world.pages.get(page_name)
        if self.project.world is not world:
            if shown is not None:
                self._take_snapshot(shown)
        elif shown is not None and len(self.project.log) != logged:  # something ran
            self.interface = self._interface_of(shown)
            self.send_chunk(page_name, from_tick, printed)
        if problem is not None:
            raise MessageError(problem.describe())

    def _page_switched(self, _change: Any = None) -> None:
        """The view's page selector chose another page: offer that page's turtles."""
        shown = self.project.world.pages.get(self.page)
        if shown is None:
            return
        labels, numbers = observer_choices(shown)
        with self.hold_sync():
            self.observer_turtles = numbers
            self.observer_labels = labels
            self.observer_choice = 0


def view(project: Project, **options_: Any) -> PageWidget:
    """Give the widget of a project's current page (options as for `PageWidget`)."""
    return PageWidget(project, **options_)
