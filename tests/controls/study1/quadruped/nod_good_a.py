"""Control (correct): a single, clear body nod: the nose pitches down and comes back level."""


def nod(pitch: float = 0.3, speed_scale: float = 0.6):
    """Pitch the body nose-down by `pitch` once and come back level."""
    set_body_pose(pitch=pitch, speed_scale=speed_scale)
    set_body_pose(pitch=0.0, speed_scale=speed_scale)
