"""mwturtle: MicroWorlds-style Logo with glass planes, frames of reference and fields."""

from .errors import LogoError
from .project import Project

__all__ = ["LogoError", "Project"]
__version__ = "0.1.0"
