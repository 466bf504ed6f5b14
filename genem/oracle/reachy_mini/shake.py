"""Oracle animator: Shake the head (Reachy Mini).

The head turns left and right on the body twice, the swings getting smaller, with a slight counter-roll on each
swing (a real head does not turn as a rigid cylinder) and the antennas splayed a little in mild disapproval; the
body stays still and the head ends straight ahead.
"""


def swing(yaw: float = 0.45, roll: float = 0.06, seconds: float = 0.3):
    """Turn the head to `yaw` with a small roll against the turn."""
    set_head_pose(yaw=yaw, roll=-roll if yaw > 0 else roll, duration=seconds)


def shake(angle: float = 0.45, times: int = 2, beat: float = 0.3, decay: float = 0.8, splay: float = 0.15):
    """Shake the head: antennas splay, the head swings left and right `times` times (each `decay` times the
    last), then it looks straight ahead and the antennas come back."""
    look_forward(duration=0.5)
    set_antennas(left=splay, right=splay, duration=0.2)
    a = angle
    for i in range(times):
        swing(yaw=a, roll=0.06, seconds=beat)
        swing(yaw=-a, roll=0.06, seconds=beat * 1.6)
        a = a * decay
    set_head_pose(duration=beat)
    set_antennas(duration=0.2)
