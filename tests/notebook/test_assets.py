"""The player's JavaScript: found, bundled into one valid module, reading the traits
Python declares."""

from __future__ import annotations

import re
import shutil
import subprocess

import pytest

from mwturtle.notebook.assets import MODULES, js_bundle, js_directory
from mwturtle.notebook.widget import PageWidget


def test_the_js_modules_are_found_and_bundled() -> None:
    folder = js_directory()
    assert all((folder / name).is_file() for name in MODULES)
    bundle = js_bundle()
    assert "import " not in re.sub(r"//.*", "", bundle).replace("imported", "")
    assert bundle.count("export default") == 1
    assert "https://" not in bundle and "http://" not in bundle, "nothing loads from a CDN"


@pytest.mark.skipif(shutil.which("node") is None, reason="node is not installed")
@pytest.mark.parametrize("entry", ["widget.js", "standalone.js"])
def test_the_bundle_is_one_valid_es_module(tmp_path, entry: str) -> None:
    path = tmp_path / "bundle.mjs"
    path.write_text(js_bundle(entry), encoding="utf-8")
    subprocess.run(["node", "--check", str(path)], check=True, capture_output=True)
    listing = subprocess.run(
        [
            "node",
            "--input-type=module",
            "-e",
            f"import * as m from {str(path)!r}; console.log(Object.keys(m).sort().join(' '))",
        ],
        check=True,
        capture_output=True,
        text=True,
    )
    expected = (
        "PageView RECEIVERS TRAITS default"
        if entry == "widget.js"
        else "StandaloneModel mountStandalone"
    )
    assert listing.stdout.split() == expected.split()


def test_the_traits_python_declares_are_the_ones_js_reads() -> None:
    declared = {
        name
        for name in PageWidget.class_trait_names(sync=True)
        if not name.startswith("_")
        and name not in {"layout", "tabbable", "tooltip", "comm", "keys", "log"}
    }
    source = (js_directory() / "widget.js").read_text(encoding="utf-8")
    listed = set(
        re.findall(r'"(\w+)"', source[source.index("export const TRAITS") : source.index("];")])
    )
    read = set(re.findall(r'model\.get\("(\w+)"\)', source))
    written = set(re.findall(r'model\.set\("(\w+)"', source))
    watched = set(re.findall(r'"change:(\w+)"', source))
    assert declared == listed
    assert read | written | watched <= declared
    assert read | watched == declared, "every declared trait is read or watched by the browser"
