def c_head_up_two_seconds(pitch: float = 0.3):
    """Raise the nose and hold it (wrong: never brings it back level)."""
    set_body_pose(pitch=-pitch, speed_scale=0.8)
    wait(seconds=2.0)
