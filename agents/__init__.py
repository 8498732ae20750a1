"""Contact-selection agents (in progress: see the issues)."""
