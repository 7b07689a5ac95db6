"""Stage 5: the simulator and the agents' observe-explain-replan loop."""
