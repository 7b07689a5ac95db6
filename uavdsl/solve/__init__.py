"""Stage 4: the centralized mission planner on clingo (multi-shot, lexicographic)."""
