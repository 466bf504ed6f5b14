def f_eighty_cm_blinking_green_no_sound():
    """A dimmer green blink and a slower drive, the light off a moment after."""
    set_leds(color="green", pattern="blink", brightness=0.7)
    walk(distance=0.8, speed=0.3)
    wait(seconds=0.5)
    leds_off()
