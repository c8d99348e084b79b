"""Helpers shared by several test modules (on the tests' path: ``from helpers… import``)."""
