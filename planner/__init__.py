"""BRLV multi-contact planner (Noda et al.): key poses that keep away from the TFM limits."""

__version__ = "0.1.0"
