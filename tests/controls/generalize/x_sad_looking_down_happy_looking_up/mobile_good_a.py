def x_sad_looking_down_happy_looking_up():
    """Head down, sad sound; head up, happy sound; back to level."""
    tilt_head(angle=0.5)
    play_sound(sound="sad")
    wait(seconds=1.3)
    tilt_head(angle=-0.4)
    play_sound(sound="happy")
    wait(seconds=1.1)
    look_forward()
