"""The browser player's JavaScript: the ES modules of `js/`, joined into one module.

The modules import each other (`import { x } from "./y.js"`), which a widget's front end
cannot resolve: anywidget loads its module from a string. So `js_bundle` joins them in
dependency order, each module but the entry in a function scope of its own whose exports
become an object (`__mw_colors`), and every relative import a destructuring of that object.
The entry module stays at the top, an ES module with its own exports. No build tool, no
npm: the files in `js/` are what runs, in node's tests as in the browser.

`js/` sits beside the package in a source checkout and inside it (`mwturtle/js`) in a wheel
(pyproject.toml's force-include); `js_directory` finds either.
"""

from __future__ import annotations

import functools
import re
from pathlib import Path

# Dependency order: each module imports only modules before it.
MODULES = (
    "colors.js",
    "tables.js",
    "decode.js",
    "recording.js",
    "observer.js",
    "layout.js",
    "shape_library.js",
    "pictures.js",
    "schedule.js",
    "fills.js",
    "marking.js",
    "slices.js",
    "crowd.js",
    "player.js",
    "icons.js",
    "toolbar.js",
    "controls.js",
    "input.js",
    "livelog.js",
    "texts.js",
    "theme.js",
    "keys.js",
    "overlay.js",
    "chrome.js",
    "exports.js",
    "plots.js",
    "widget.js",
)
STANDALONE = "standalone.js"

_IMPORT = re.compile(r'^import\s*\{([^}]*)\}\s*from\s*"\./([\w-]+)\.js";\s*$', re.MULTILINE)
_EXPORT_NAME = re.compile(
    r"^export\s+(?:async\s+)?(?:function\*?|class|const|let)\s+([A-Za-z_$][\w$]*)", re.MULTILINE
)
_EXPORT_DEFAULT = re.compile(r"^export\s+default\s+[^;]+;\s*$", re.MULTILINE)
_EXPORT = re.compile(r"^export\s+(?=(?:async\s+)?(?:function|class|const|let)\b)", re.MULTILINE)


def js_directory() -> Path:
    """Give the folder holding the player's modules (in the package, or in the checkout)."""
    package = Path(__file__).resolve().parents[1]
    for candidate in (package / "js", package.parent / "js"):
        if (candidate / MODULES[-1]).is_file():
            return candidate
    raise FileNotFoundError(f"the player's JavaScript is not in {package}/js nor ../js")


def _scope_name(module: str) -> str:
    return "__mw_" + module.replace("-", "_")


def _imports_as_destructuring(match: re.Match[str]) -> str:
    names = [part.strip() for part in match.group(1).split(",") if part.strip()]
    fields = [name.replace(" as ", ": ") for name in names]
    return f"const {{ {', '.join(fields)} }} = {_scope_name(match.group(2))};"


def _module(name: str, entry: bool) -> str:
    text = (js_directory() / name).read_text(encoding="utf-8")
    text = _IMPORT.sub(_imports_as_destructuring, text)
    if entry:
        return f"// ---- {name} ----\n{text}"
    exports = _EXPORT_NAME.findall(text)
    body = _EXPORT.sub("", _EXPORT_DEFAULT.sub("", text))
    scope = _scope_name(name.removesuffix(".js"))
    return (
        f"// ---- {name} ----\nconst {scope} = (() => {{\n{body}\n"
        f"return {{ {', '.join(exports)} }};\n}})();"
    )


@functools.cache
def js_bundle(entry: str = "widget.js") -> str:
    """Give the player as one ES module whose exports are those of `entry`.

    `entry` is "widget.js" for the widget, or "standalone.js" for the offline HTML player.
    """
    names = [*MODULES] if entry == "widget.js" else [*MODULES, entry]
    return "\n".join(_module(name, entry=(name == entry)) for name in names)
