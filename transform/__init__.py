"""The rule engine: loads rule modules, matches DRS shapes, instantiates ASP templates as clingo AST."""
