def n_self_test_everything_but_lights():
    """A nod, a chime, and a clockwise full circle at a slower speed."""
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    play_sound(sound="chime")
    rotate(angle=-2 * math.pi, speed=0.8)
