"""Payload-mass estimation for the baggage cell: recursive least squares, flight statistics."""

__version__ = "0.1.0"
