"""The world: pages, turtles on their glass planes, frames of reference, pens, dynamics."""
