"""Control (correct): three quick small nods with the head sinking a little, antennas still."""


def nod(times: int = 3, depth: float = 0.22, beat: float = 0.15):
    """Nod three times quickly, the head dipping and sinking a few millimetres each time."""
    for i in range(times):
        set_head_pose(pitch=depth, z=-0.008, duration=beat)
        set_head_pose(pitch=0.0, z=0.0, duration=beat)
