"""Scenes: environment bodies and contact-state candidates for the planner."""
