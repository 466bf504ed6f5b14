"""Control (wrong): the nose goes down and stays down: a held bow, not a nod."""


def nod(pitch: float = 0.3, hold: float = 2.0):
    """Pitch the body nose-down and hold it."""
    set_body_pose(pitch=pitch, speed_scale=0.6)
    wait(seconds=hold)
