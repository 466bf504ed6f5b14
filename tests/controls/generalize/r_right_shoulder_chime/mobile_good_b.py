def r_right_shoulder_chime():
    """A gentler half look to the right, the chime while held there, then straight ahead."""
    pan_head(angle=-0.8, speed=0.8)
    wait(seconds=0.3)
    play_sound(sound="chime")
    wait(seconds=1.2)
    pan_head(angle=0.0, speed=0.8)
