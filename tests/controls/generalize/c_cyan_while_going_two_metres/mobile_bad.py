def c_cyan_while_going_two_metres():
    """Drive two metres, then show cyan (wrong: the light comes on only after the drive)."""
    move_forward(distance=2.0, speed=0.5)
    set_light(color="cyan", pattern="solid", duration=2.0)
