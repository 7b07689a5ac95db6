"""Stage 2: AST -> checked Mission; semantic errors (E...) and lint warnings (W...)."""
