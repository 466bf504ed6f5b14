def b_sad_then_hang_head(drop: float = -0.15, pitch: float = 0.25):
    """Sad sound, then sink the body low with the nose down, and hold it."""
    play_sound(sound="sad")
    wait(seconds=1.4)
    set_body_pose(height=drop, pitch=pitch, speed_scale=0.3)
