def x_sad_looking_down_happy_looking_up():
    """Sound and look started together, at a gentler head speed."""
    play_sound(sound="sad")
    tilt_head(angle=0.4, speed=2.0)
    wait(seconds=1.2)
    play_sound(sound="happy")
    tilt_head(angle=-0.35, speed=2.0)
    wait(seconds=1.0)
