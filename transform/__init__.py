"""The rule engine: loads rule modules, matches DRS shapes, fills ASP templates, validates."""
