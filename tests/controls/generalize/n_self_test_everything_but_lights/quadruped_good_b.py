def n_self_test_everything_but_lights():
    """A body-pitch dip, a happy sound, and a full circle clockwise."""
    set_body_pose(pitch=0.2)
    set_body_pose()
    play_sound(sound="happy")
    rotate(angle=-6.28, speed=0.9)
