"""Shared pieces of every AOSTP node package: topic names and QoS, node parameter helpers,
the typed verdict enums, readiness, and the IATA BSM codec (docs/architecture.md)."""
