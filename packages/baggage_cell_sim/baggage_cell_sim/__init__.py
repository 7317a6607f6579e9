"""Simulated airport baggage cell: BSM codec, bags, plant, controller, vision, smoke demo."""

__version__ = "0.1.0"
