"""Learned-skill programs for the composability benchmark (Table 3); data, never imported as code."""
