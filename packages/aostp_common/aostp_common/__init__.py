"""Shared pieces of every AOSTP node package: topic names and QoS, node parameter helpers,
the typed verdict enums, readiness, stamps (seconds <-> Time), /diagnostics messages, and the
IATA BSM codec (docs/architecture.md)."""
