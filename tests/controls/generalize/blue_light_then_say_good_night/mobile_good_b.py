def blue_light_then_say_good_night(brightness: float = 0.6, pause: float = 1.0):
    """A soft blue light, a moment's pause with the head level, the words, then the light off."""
    set_light(color="blue", pattern="solid", brightness=brightness)
    look_forward(speed=1.0)
    wait(seconds=pause)
    say(text="good night, everyone", wait=True)
    wait(seconds=0.5)
    lights_off()
