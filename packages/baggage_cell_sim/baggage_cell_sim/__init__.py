"""Simulated airport baggage cell: flights and bags, the MANUTEC r3 plant and its control law,
the pick-and-place cycle, the joint-sensor and vision models, and their nodes."""

__version__ = "0.1.0"
