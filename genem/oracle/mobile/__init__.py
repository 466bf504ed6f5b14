"""The oracle animator's programs for the mobile robot, one file per behaviour (read as text, never imported)."""
