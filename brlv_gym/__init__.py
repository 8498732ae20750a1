"""Gymnasium environments over the BRLV planner (in progress: see the issues)."""

__version__ = "0.1.0"
