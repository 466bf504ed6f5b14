"""The oracle animator's programs for the quadruped, one file per behaviour (read as text, never imported)."""
