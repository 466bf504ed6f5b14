def q_be_apologetic_stay_on_spot():
    """The sad sound and a slow bow of the head with a sideways look, without a word."""
    play_sound(sound="sad")
    pan_head(angle=-0.2, speed=0.8)
    tilt_head(angle=0.5, speed=1.0)
    tilt_head(angle=0.0, speed=0.6)
    look_forward()
