"""Identification of the settings the paper leaves unstated, from its Table 1 (Case 1 only)."""
