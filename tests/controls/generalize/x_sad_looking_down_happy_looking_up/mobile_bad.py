def x_sad_looking_down_happy_looking_up():
    """The sounds swapped: happy looking down, sad looking up."""
    tilt_head(angle=0.5)
    play_sound(sound="happy")
    wait(seconds=1.1)
    tilt_head(angle=-0.4)
    play_sound(sound="sad")
    wait(seconds=1.3)
    look_forward()
