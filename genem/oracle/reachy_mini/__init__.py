"""The oracle animator's programs for Reachy Mini, one file per behaviour it performs (read as text, never imported)."""
