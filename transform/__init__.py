"""The rule engine: loads rule modules, matches DRS shapes and instantiates ASP templates.

The instantiated templates are clingo AST.
"""
