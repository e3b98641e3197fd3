"""Controllers: the baseline (constant set-point A/C, rule split), eco-driving and its approach
planner, the hierarchical A/C MPC, and the open-loop replay of an optimizer's schedule."""
