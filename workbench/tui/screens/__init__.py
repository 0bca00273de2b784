"""Screens shown over the workbench (the key list, F1)."""
