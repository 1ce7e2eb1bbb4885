"""Configuration search: one IK branch and torch turn per path, and restarts of welds no configuration makes whole.

Scored by the constraint table's margin constraints.
"""
