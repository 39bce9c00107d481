"""Views of a recording: the observer transform and the static renderers (PNG, SVG)."""
