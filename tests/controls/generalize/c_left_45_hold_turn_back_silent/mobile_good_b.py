def c_left_45_hold_turn_back_silent(angle: float = 0.785):
    """A slower turn, a blue light while holding the pose, then back and the light off."""
    rotate(angle=angle, speed=0.6)
    set_light(color="blue", pattern="solid", duration=2.0)
    wait(seconds=2.0)
    rotate(angle=-angle, speed=0.6)
    lights_off()
