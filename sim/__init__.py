"""Simulators: the plant (forward simulation that scores every policy), the SUMO corridor and its
network build, the plan follower, and the replay of optimizers' solutions on the plant."""
