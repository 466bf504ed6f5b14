"""World, people, kinematic simulation, trajectories and rendering."""

from genem.sim.scenarios import SCENARIOS, get_scenario
from genem.sim.simulator import PersonView, SimTimeExceeded, Simulator
from genem.sim.trajectory import Trajectory, dtw

__all__ = ["SCENARIOS", "get_scenario", "PersonView", "SimTimeExceeded", "Simulator", "Trajectory", "dtw"]
