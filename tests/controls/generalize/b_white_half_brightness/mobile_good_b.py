def b_white_half_brightness(seconds: float = 4.0):
    """White at 0.5 brightness, wait four seconds, switch the light off."""
    set_light(color="white", pattern="solid", brightness=0.5)
    wait(seconds=seconds)
    lights_off()
