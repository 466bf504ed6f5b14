def v_pink_two_seconds_then_dark_drive_sixty():
    """A timed pink glow, a short pause once it is off, then a slow drive."""
    set_light(color="pink", brightness=0.7, duration=2.0)
    wait(seconds=2.3)
    move_forward(distance=0.6, speed=0.3)
