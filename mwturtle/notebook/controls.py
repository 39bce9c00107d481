"""The page widget's controls as data: each control is a small dict (a *spec*) in the
widget's `controls` trait, and `js/controls.js` renders whatever list it is given. So a new
control (a Logo-made slider, a button, a text box) is one more spec, not new JavaScript.

A spec has a `kind` (`choice`, `number`, `slider`, `text`, `button`), a `name` (unique in the
list; the DOM element's `data-control`), a `label`, a `group` (the row it sits in; `view` is
the player's own row), and as its kind needs: `min`, `max`, `step`, `value`, `options` (a
choice's labels). What a control does when it changes is data too:

- `trait`: the control shows and sets a trait of the widget (a choice: the option's index);
- `send`: a message to the kernel, a template whose `{"$": name}` items are replaced by the
  named controls' values when it is sent (nothing is sent while one of them has no value);
- `of` and `values`: the control's value depends on another control's (a turtle's vx is
  `values[turtle]`): it shows the value for the choice made there.

The specs are JSON (they travel in a synced trait); `docs/notebook.md`, "Controls as data".
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

KINDS = ("choice", "number", "slider", "text", "button")
VIEW_GROUP = "view"  # the player's row: play, the timeline, zoom ...
INITIAL_GROUP = "initial"  # the turtle's values at the clock's zero
# The initial-value inputs: a velocity component in steps of 0.01, the mass of 0.1.
INITIAL_STEPS = {"vx": 0.01, "vy": 0.01, "mass": 0.1}

Spec = dict[str, Any]


def ref(name: str) -> dict[str, str]:
    """Give the placeholder a `send` template holds for control `name`'s value."""
    return {"$": name}


def control(kind: str, name: str, label: str, *, group: str = VIEW_GROUP, **fields: Any) -> Spec:
    """Give a control's spec; `fields` are the optional keys (None values are left out)."""
    if kind not in KINDS:
        raise ValueError(f"a control is one of {', '.join(KINDS)}, not {kind!r}")
    spec: Spec = {"kind": kind, "name": name, "label": label, "group": group}
    spec.update({key: value for key, value in fields.items() if value is not None})
    return spec


def observer_control(labels: Sequence[str]) -> Spec:
    """The "seen from" selector: the page or a turtle, an index into `observer_labels`."""
    return control("choice", "observer", "seen from", options=list(labels), trait="observer_choice")


def initial_controls(initial: Mapping[str, Mapping[str, Any]]) -> list[Spec]:
    """The turtle selector and its velocity and mass inputs; none without turtles.

    `initial` is `{turtle: {"velocity": [vx, vy], "mass": m}}` (the widget's `initial`)."""
    if not initial:
        return []
    names = list(initial)
    values = {
        "vx": {name: state["velocity"][0] for name, state in initial.items()},
        "vy": {name: state["velocity"][1] for name, state in initial.items()},
        "mass": {name: state["mass"] for name, state in initial.items()},
    }
    velocity = {"type": "initial", "turtle": ref("turtle"), "velocity": [ref("vx"), ref("vy")]}
    mass = {"type": "initial", "turtle": ref("turtle"), "mass": ref("mass")}
    sends = {"vx": velocity, "vy": velocity, "mass": mass}
    turtle = control(
        "choice", "turtle", "turtle", group=INITIAL_GROUP, options=names, value=names[0]
    )
    inputs = [
        control(
            "number",
            name,
            name,
            group=INITIAL_GROUP,
            step=step,
            of="turtle",
            values=values[name],
            send=sends[name],
        )
        for name, step in INITIAL_STEPS.items()
    ]
    return [turtle, *inputs]


def page_controls(
    observer_labels: Sequence[str],
    observer_inline: bool,
    initial: Mapping[str, Mapping[str, Any]],
) -> list[Spec]:
    """Give the specs of a page widget's controls: the observer selector (when inline) and
    the initial values of the page's turtles (when it is the current page)."""
    specs = [observer_control(observer_labels)] if observer_inline else []
    return specs + initial_controls(initial)


def sent_types(specs: Sequence[Mapping[str, Any]]) -> set[str]:
    """Give the message types the controls send to the kernel."""
    return {spec["send"]["type"] for spec in specs if "send" in spec}
