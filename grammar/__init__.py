"""The LSNL: grammar (lsnl.lark), its loader, and the semantics that turns parse trees into DRSs."""
