"""The page widget: a canvas the browser draws (`PagePlayer`, an anywidget whose front end
is `js/widget.js`), with an observer dropdown and initial velocity and mass sliders
(`PageWidget`, the box the `%%logo` magic displays).

Python only sends data: the recording in chunks (`serialization`), on the browser's request.
Playing, stepping, scrubbing, zooming and switching the observer happen in the browser. The
kernel computes when asked: the next ticks of a live page, or a run recomputed from tick 0
after a slider moved. See docs/notebook.md for the protocol.
"""

from __future__ import annotations

import base64
import weakref
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import anywidget
import ipywidgets
import traitlets

from ..errors import LogoError
from ..project import Project
from ..views.png import render_png
from ..world.page import Page
from .assets import js_bundle
from .frontends import options
from .serialization import chunk_message
from .summary import page_summary

MAX_ADVANCE = 600  # ticks one request may make the kernel compute
PAGE_LABEL = "page"
VELOCITY_RANGE = 5.0  # slider range, units per tick, widened to fit the initial values
MASS_RANGE = (0.1, 10.0)
ERRORS_SENT = 5  # the latest process errors go with each chunk, for the status line


class PagePlayer(anywidget.AnyWidget):
    """The canvas: plays a page's recording in the browser. Its traits are view state the
    browser reads (`js/widget.js` lists the same names in TRAITS)."""

    _esm = js_bundle()

    # The page shown, and the pages the page selector offers.
    page = traitlets.Unicode("").tag(sync=True)
    pages = traitlets.List(traitlets.Unicode()).tag(sync=True)
    # The canvas size in CSS pixels.
    width = traitlets.Int(640).tag(sync=True)
    height = traitlets.Int(480).tag(sync=True)
    # Ticks per second while playing; 0 is as fast as possible.
    speed = traitlets.Float(60.0).tag(sync=True)
    # The observer: a position in `observer_turtles` (turtle numbers, -1 the page), which
    # the observer dropdown's index is linked to in the browser; `observer_labels` names them.
    observer_choice = traitlets.Int(0, allow_none=True).tag(sync=True)
    observer_turtles = traitlets.List(traitlets.Int(), [-1]).tag(sync=True)
    observer_labels = traitlets.List(traitlets.Unicode(), [PAGE_LABEL]).tag(sync=True)
    # Show an observer selector inside the canvas's controls (the offline player does).
    observer_inline = traitlets.Bool(False).tag(sync=True)
    # Changes when the run was recomputed from tick 0: the browser drops what it holds.
    generation = traitlets.Int(0).tag(sync=True)
    # Changes when a cell changed the project: the browser asks for what is new.
    revision = traitlets.Int(0).tag(sync=True)

    def __init__(self, link: ProjectLink, **traits: Any) -> None:
        unknown = set(traits) - set(self.class_trait_names(sync=True))
        if unknown:
            raise TypeError(f"PagePlayer got unknown arguments: {', '.join(sorted(unknown))}")
        super().__init__(**traits)
        self.link = link
        self.sent_messages = 0  # chunks sent, for the tests
        self.on_msg(self._on_message)

    def __repr__(self) -> str:
        return f"PagePlayer(page={self.page!r})"

    def _on_message(self, _widget: Any, content: dict[str, Any], _buffers: list[bytes]) -> None:
        """Answer the browser: {type: "request", page, from_tick, generation, advance}."""
        if not isinstance(content, dict) or content.get("type") != "request":
            return
        page_name = str(content.get("page") or self.page)
        if page_name not in self.link.project.world.pages:
            return
        from_tick = int(content.get("from_tick") or 0)
        advance = max(0, min(int(content.get("advance") or 0), MAX_ADVANCE))
        if content.get("generation") != self.link.generation:
            from_tick = 0  # the browser holds a recording from before a recomputation
        output = ""
        if advance:
            output = self.link.advance(page_name, from_tick, advance)
        self.send_chunk(page_name, from_tick, output)

    def send_chunk(self, page_name: str, from_tick: int, output: str = "") -> None:
        """Send the records of a page from `from_tick` on to every view of this widget."""
        page = self.link.project.world.pages[page_name]
        message = chunk_message(
            page.recording,
            page=page_name,
            generation=self.link.generation,
            tick_from=from_tick,
            live=page.scheduler.alive,
            errors=self.link.errors(page_name)[-ERRORS_SENT:],
        )
        content, buffers = message.content(options.chunk_transport())
        if output:
            content["output"] = output
        self.send(content, buffers)
        self.sent_messages += 1


class ProjectLink:
    """What the widgets of one project share: its generation, and the views to tell when a
    cell or a slider changed the project."""

    def __init__(self, project: Project) -> None:
        self.project = project
        self.generation = 0
        self.notes: dict[str, list[str]] = {}  # errors of live ticks and recomputations
        self._views: weakref.WeakSet[PageWidget] = weakref.WeakSet()

    def add(self, view: PageWidget) -> None:
        self._views.add(view)

    def views(self) -> Iterator[PageWidget]:
        """Give the open views of the project."""
        return iter(list(self._views))

    def errors(self, page_name: str) -> list[str]:
        """Give the descriptions of the errors of a page's processes and live ticks."""
        page = self.project.world.pages[page_name]
        reports = [report.describe() for report in page.scheduler.errors]
        return reports + self.notes.get(page_name, [])

    def advance(self, page_name: str, from_tick: int, ticks: int) -> str:
        """Run a live page for `ticks` more ticks, unless the browser asking already has
        them; gives what the processes printed."""
        world = self.project.world
        page = world.pages[page_name]
        if not page.scheduler.alive or page.recording.last_tick - from_tick >= ticks:
            return ""
        previous = world.page
        world.page = page  # processes of that page talk to its turtles
        try:
            return self.project.run("", ticks=ticks)
        except LogoError as error:
            self.notes.setdefault(page_name, []).append(error.describe())
            return getattr(error, "output", "")
        finally:
            world.page = previous
            self.changed(refresh_data=False)

    def changed(self, *, refresh_data: bool = True) -> None:
        """Tell every view the project changed (a cell ran): new turtles, pages, data."""
        for view in self.views():
            view.sync_from_project(refresh_data=refresh_data)

    def recomputed(self) -> None:
        """Tell every view the run was recomputed from tick 0: they drop what they hold."""
        self.generation += 1
        for view in self.views():
            view.player.generation = self.generation
            view.sync_from_project(refresh_data=False)


_links: weakref.WeakKeyDictionary[Project, ProjectLink] = weakref.WeakKeyDictionary()


def link_for(project: Project) -> ProjectLink:
    """Give the link shared by the widgets of a project."""
    link = _links.get(project)
    if link is None:
        link = _links[project] = ProjectLink(project)
    return link


def _png_base64(png: bytes) -> str:
    return base64.b64encode(png).decode("ascii")


class PageWidget(ipywidgets.VBox):
    """A page of a project in the notebook: the canvas, the observer dropdown, and sliders
    for the initial velocity and mass of a turtle.

    Its output also holds a PNG of the page at its last tick and a text summary, for every
    place where the widget cannot run (see `frontends`).
    """

    def __init__(
        self,
        project: Project,
        *,
        page: str | None = None,
        observer: str | None = None,
        width: int = 640,
        height: int = 480,
        speed: float = 60.0,
    ) -> None:
        self.project = project
        self.link = link_for(project)
        page_name = page or project.world.page.name
        if page_name not in project.world.pages:
            raise ValueError(f"there is no page named {page_name}")
        self.player = PagePlayer(
            self.link,
            page=page_name,
            width=width,
            height=height,
            speed=speed,
            generation=self.link.generation,
        )
        self.observer_dropdown = ipywidgets.Dropdown(description="seen from", options=[PAGE_LABEL])
        self.turtle_dropdown = ipywidgets.Dropdown(description="turtle", options=[])
        slider = {"continuous_update": False, "readout_format": ".2f"}
        self.vx_slider = ipywidgets.FloatSlider(
            description="vx", min=-VELOCITY_RANGE, max=VELOCITY_RANGE, step=0.01, **slider
        )
        self.vy_slider = ipywidgets.FloatSlider(
            description="vy", min=-VELOCITY_RANGE, max=VELOCITY_RANGE, step=0.01, **slider
        )
        self.mass_slider = ipywidgets.FloatSlider(
            description="mass", min=MASS_RANGE[0], max=MASS_RANGE[1], step=0.1, value=1.0, **slider
        )
        self._loading = False
        self._recorded_observer: int | None = None
        self._sync_choices(initial_observer=observer)
        # In the browser, so that a switch redraws at once, with no kernel round trip.
        self._observer_link = ipywidgets.jslink(
            (self.observer_dropdown, "index"), (self.player, "observer_choice")
        )
        self.turtle_dropdown.observe(self._load_initial, "value")
        for control in (self.vx_slider, self.vy_slider):
            control.observe(self._velocity_changed, "value")
        self.mass_slider.observe(self._mass_changed, "value")
        self.player.observe(self._page_changed, "page")
        self._load_initial()
        sliders = ipywidgets.HBox(
            [self.turtle_dropdown, self.vx_slider, self.vy_slider, self.mass_slider]
        )
        super().__init__(children=[ipywidgets.HBox([self.observer_dropdown]), self.player, sliders])
        self.link.add(self)

    # --- what it shows ---------------------------------------------------------------------

    @property
    def page(self) -> Page:
        """The page shown."""
        return self.project.world.pages[self.player.page]

    @property
    def observer(self) -> int | None:
        """The turtle number the page is seen from, or None for the page itself."""
        choice = self.player.observer_choice
        turtles = self.player.observer_turtles
        if choice is None or not 0 <= choice < len(turtles) or turtles[choice] < 0:
            return None
        return turtles[choice]

    def _observer_name(self) -> str | None:
        observer = self.observer
        return None if observer is None else self.page.recording.turtle_names[observer]

    def summary(self) -> str:
        """Give the text summary of the page (page, tick, every turtle's state)."""
        return page_summary(self.page, self._observer_name())

    def png(self) -> bytes:
        """Give a PNG of the page at its last tick, seen as the widget shows it."""
        return render_png(
            self.page.recording,
            None,
            self.observer,
            width=self.player.width,
            height=self.player.height,
        )

    def __repr__(self) -> str:
        page = self.page
        return f"PageWidget(page={page.name!r}, tick={page.tick}, turtles={len(page.turtles)})"

    def _repr_mimebundle_(self, **kwargs: Any) -> Any:
        """Give the widget view, a PNG (where it helps, see `frontends`) and the summary."""
        bundle = super()._repr_mimebundle_(**kwargs)
        if bundle is None:
            return None
        data, metadata = bundle if isinstance(bundle, tuple) else (bundle, None)
        data = dict(data)
        data["text/plain"] = self.summary()
        if options.wants_png():
            data["image/png"] = _png_base64(self.png())
        return (data, metadata) if metadata is not None else data

    def save(self, path: str | Path, **export_options: Any) -> Path:
        """Write the page to `path`: .png, .svg, .gif or .html (see `export.save`)."""
        from .export import save  # noqa: PLC0415 - exports load Pillow's GIF code

        return save(self.page.recording, path, observer=self.observer, **export_options)

    # --- keeping up with the project -----------------------------------------------------

    def _sync_choices(self, initial_observer: str | None = None) -> None:
        """Offer the page's pages and turtles; follow a `transfix` the cell made."""
        page = self.page
        recording = page.recording
        player = self.player
        player.pages = list(self.project.world.pages)
        turtles = list(page.turtles.values())
        labels = [PAGE_LABEL, *(turtle.name for turtle in turtles)]
        numbers = [-1, *(turtle.index for turtle in turtles)]
        current = self.observer
        recorded = recording.observer_at()
        if initial_observer is not None:
            wanted = initial_observer.lower()
            if wanted != PAGE_LABEL and wanted not in page.turtles:
                raise ValueError(f"there is no turtle named {initial_observer} to look from")
            current = None if wanted == PAGE_LABEL else page.turtles[wanted].index
        elif recorded != self._recorded_observer:
            current = recorded  # a transfix (or untransfix) since the last look
        self._recorded_observer = recorded
        choice = numbers.index(current) if current in numbers else 0
        with self.hold_sync(), player.hold_sync():
            player.observer_turtles = numbers
            player.observer_labels = labels
            self.observer_dropdown.options = labels
            self.observer_dropdown.index = choice
            player.observer_choice = choice
        names = [turtle.name for turtle in turtles]
        if list(self.turtle_dropdown.options) != names:
            self._loading = True
            try:
                self.turtle_dropdown.options = names
                if names and self.turtle_dropdown.value is None:
                    self.turtle_dropdown.value = names[0]
            finally:
                self._loading = False

    def sync_from_project(self, *, refresh_data: bool = True) -> None:
        """Catch up with the project after a cell ran or the run was recomputed."""
        if self.player.page not in self.project.world.pages:
            return
        self._sync_choices()
        if refresh_data:
            self.player.revision += 1
        self._load_initial()

    def _page_changed(self, _change: Any = None) -> None:
        self._sync_choices()
        self._load_initial()

    # --- sliders: the initial state, recomputed from tick 0 ------------------------------

    @property
    def can_recompute(self) -> bool:
        """Whether the project can change initial values and recompute its run."""
        return hasattr(self.project, "set_initial") and hasattr(self.project, "initial_state")

    def _load_initial(self, _change: Any = None) -> None:
        """Show the chosen turtle's initial velocity and mass on the sliders."""
        sliders = (self.vx_slider, self.vy_slider, self.mass_slider)
        name = self.turtle_dropdown.value
        if not self.can_recompute or name is None:
            for control in sliders:
                control.disabled = True
            return
        state = self.project.initial_state().get(name)
        if state is None:
            for control in sliders:
                control.disabled = True
            return
        vx, vy = (float(value) for value in state.get("velocity", (0.0, 0.0)))
        mass = float(state.get("mass", 1.0))
        self._loading = True
        try:
            for control, value in ((self.vx_slider, vx), (self.vy_slider, vy)):
                reach = max(VELOCITY_RANGE, 2 * abs(value))
                control.min, control.max = -reach, reach
                control.value = value
            self.mass_slider.max = max(MASS_RANGE[1], 2 * mass)
            self.mass_slider.value = mass
            for control in sliders:
                control.disabled = False
        finally:
            self._loading = False

    def _recompute(self, **initial: Any) -> None:
        name = self.turtle_dropdown.value
        if self._loading or name is None or not self.can_recompute:
            return
        try:
            self.project.set_initial(name, **initial)  # type: ignore[attr-defined]
        except LogoError as error:
            self.link.notes.setdefault(self.page.name, []).append(error.describe())
        self.link.recomputed()

    def _velocity_changed(self, _change: Any) -> None:
        self._recompute(velocity=(float(self.vx_slider.value), float(self.vy_slider.value)))

    def _mass_changed(self, _change: Any) -> None:
        self._recompute(mass=float(self.mass_slider.value))


def view(project: Project, **options_: Any) -> PageWidget:
    """Give the widget of a project's current page (options as for `PageWidget`)."""
    return PageWidget(project, **options_)
