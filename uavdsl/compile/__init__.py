"""Stage 3: checked Mission -> ASP instance facts and domain modules."""
