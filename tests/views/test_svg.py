"""SVG rendering: valid XML, compact grouping, the same geometry as the PNG."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET

import numpy as np

from mwturtle.recording import Recording
from mwturtle.views.svg import render_svg
from tests.views.scenes import circle

SVG = "{http://www.w3.org/2000/svg}"


def parse(document: str) -> ET.Element:
    return ET.fromstring(document)


def path_points(path: ET.Element) -> list[np.ndarray]:
    """Each subpath of a path's `d` as an (n, 2) array."""
    subpaths = [part for part in re.split(r"M", path.attrib["d"]) if part.strip()]
    return [np.array(re.split(r"[ L]+", part.strip()), float).reshape(-1, 2) for part in subpaths]


def test_the_document_is_valid_svg(page_scene: Recording) -> None:
    root = parse(render_svg(page_scene))
    assert root.tag == f"{SVG}svg"
    assert (root.attrib["width"], root.attrib["height"]) == ("640", "480")
    assert root.attrib["viewBox"] == "0 0 640 480"
    background = root.find(f"{SVG}rect")
    assert background is not None
    assert background.attrib["fill"] == "#ffffff"
    groups = root.findall(f"{SVG}g")
    assert [group.attrib["class"] for group in groups] == ["trails", "turtles"]


def test_the_circle_is_one_path_on_the_circle(page_scene: Recording) -> None:
    root = parse(render_svg(page_scene))
    paths = root.findall(f"{SVG}g/{SVG}path")
    assert len(paths) == 1
    assert paths[0].attrib["stroke"] == "#dc2823"
    assert paths[0].attrib["stroke-width"] == "3"
    (points,) = path_points(paths[0])
    assert len(points) == 73  # one polyline through all 72 chords
    radius = np.hypot(points[:, 0] - 320, points[:, 1] - 240)
    assert np.allclose(radius, 100, atol=0.01)


def test_trails_group_by_colour_and_width() -> None:
    recording = Recording()
    a, b = recording.add_turtle("a"), recording.add_turtle("b")
    recording.add_segment(1, a, 0, 0, 10, 0, 15, 1)
    recording.add_segment(1, b, 0, 5, 10, 5, 105, 1)  # another colour, drawn in between
    recording.add_segment(1, a, 10, 0, 20, 0, 15, 1)  # continues a's first segment
    recording.add_segment(1, a, 50, 0, 60, 0, 15, 1)  # after a pen-up gap
    recording.add_segment(1, a, 60, 0, 70, 0, 15, 4)  # same colour, other width
    paths = parse(render_svg(recording)).findall(f"{SVG}g/{SVG}path")
    styles = [(path.attrib["stroke"], path.attrib["stroke-width"]) for path in paths]
    assert styles == [("#dc2823", "1"), ("#2846c8", "1"), ("#dc2823", "4")]
    red = path_points(paths[0])
    assert [len(points) for points in red] == [3, 2]
    assert red[0][:, 0].tolist() == [320, 330, 340]


def test_turtles_are_titled_polygons(page_scene: Recording) -> None:
    root = parse(render_svg(page_scene))
    polygons = root.findall(f"{SVG}g/{SVG}polygon")
    assert [polygon.findtext(f"{SVG}title") for polygon in polygons] == ["painter", "walker"]
    walker = np.array(polygons[1].attrib["points"].split(), float).reshape(3, 2)
    assert np.allclose(walker.mean(axis=0), [520, 390], atol=0.01)  # centroid at the turtle
    assert walker[0].tolist() == [520, round(390 - 32 * 2 / 3, 2)]  # the tip, 32 px tall, up
    assert polygons[1].attrib["fill"] == "#28a03c"


def test_names_are_escaped() -> None:
    recording = Recording()
    turtle = recording.add_turtle('<a & "b">')
    recording.add_frame(0, [turtle], 0, 0, 0, True, 1, 15)
    root = parse(render_svg(recording))
    assert root.find(f"{SVG}g/{SVG}polygon/{SVG}title").text == '<a & "b">'


def test_observer_and_fit_change_the_geometry(riding_scene: Recording) -> None:
    page = render_svg(riding_scene, width=160, height=120)
    seen = render_svg(riding_scene, observer=0, width=160, height=120)
    assert page != seen
    leader = parse(seen).findall(f"{SVG}g/{SVG}polygon")[0]
    corners = np.array(leader.attrib["points"].split(), float).reshape(3, 2)
    assert np.allclose(corners.mean(axis=0), [80, 60], atol=0.01)  # the observer is centred
    fitted = parse(render_svg(riding_scene, width=120, height=120, fit=True))
    for path in fitted.findall(f"{SVG}g/{SVG}path"):
        for points in path_points(path):
            assert points.min() >= 0 and points.max() <= 120


def test_a_clean_page_has_no_paths() -> None:
    recording = Recording()
    turtle = recording.add_turtle("t")
    circle(recording, 1, turtle, (0, 0), 50, color=15, width=1)
    recording.add_event(2, "clean")
    assert parse(render_svg(recording, 1)).findall(f"{SVG}g/{SVG}path")
    assert not parse(render_svg(recording, 2)).findall(f"{SVG}g/{SVG}path")


def test_any_turtle_name_is_text_of_a_valid_document() -> None:
    """Markup, control characters and lone surrogates in a name leave the SVG valid XML."""
    names = ['</title><script>x()</script>', 'a"b&c', "tab\tbell\x07nul\x00", "lone\ud800"]
    recording = Recording()
    for name in names:
        recording.add_turtle(name)
    turtles = np.arange(len(names))
    recording.add_frame(0, turtles, 10.0 * turtles, 0.0, 0.0, True, 1.0, 15.0)
    document = render_svg(recording)
    document.encode("utf-8")  # no lone surrogate left: it can be written to a file
    titles = [title.text for title in parse(document).iter(f"{SVG}title")]
    assert titles == [
        '</title><script>x()</script>', 'a"b&c', "tab\tbell\ufffdnul\ufffd", "lone\ufffd"
    ]
    assert not list(parse(document).iter(f"{SVG}script"))
