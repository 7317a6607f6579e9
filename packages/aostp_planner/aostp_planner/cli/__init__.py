"""The ``aostp`` command line tool."""
