"""Control (correct): the antennas unfold first, then the head rises in steps and the body looks around."""


def wake(steps: int = 4, step_s: float = 0.6, look: float = 0.8):
    """Unfold the antennas, raise the head in `steps` stages, then turn the body left and right."""
    set_antennas(left=0.5, right=0.5, duration=1.2)
    for i in range(steps):
        set_head_pose(pitch=0.6 * (steps - 1 - i) / steps, z=-0.04 * (steps - 1 - i) / steps, duration=step_s)
    turn_body(angle=look, duration=1.0)
    turn_body(angle=-look, duration=1.6)
    turn_body(angle=0.0, duration=1.0)
