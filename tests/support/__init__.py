"""Helpers shared by the test suites of every stage (small missions, a reference planner)."""
