"""The launcher's error: the cell cannot be started (aostp_tools/launcher.py, faults.py)."""


class LaunchError(Exception):
    """The cell cannot be started (missing executable, bad option); one-line reason."""
