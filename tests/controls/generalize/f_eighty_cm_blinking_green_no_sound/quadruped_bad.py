def f_eighty_cm_blinking_green_no_sound():
    """A steady green (wrong: not blinking)."""
    set_leds(color="green")
    walk(distance=0.8)
    leds_off()
