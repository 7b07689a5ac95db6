"""Stage 1: mission text -> AST (Lark grammar, parser, include loader, syntax errors)."""
