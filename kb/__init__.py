"""The knowledge base: world model, taught sentences with provenance, persistence (later issues)."""
