"""The rule engine: DRS in, ASP rules with provenance out.

``ruleset`` loads the lexicon and the transformation modules (``modules``) from ``rules/``
and ``--rules`` folders; ``interpret`` applies the interpretation rules, ``engine`` matches
a DRS shape and fills the templates; ``terms`` is the term model the rules are built in;
``validation`` has clingo parse and ground every sentence's program; ``printing`` and
``canonical`` print and compare ASP; ``golden`` runs golden suites.
"""
