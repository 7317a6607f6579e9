"""Shim for colcon (ament_python) and old tools; everything is declared in setup.cfg."""

from setuptools import setup

setup()
