def f_eighty_cm_blinking_green_no_sound():
    """Blink green, go 80 cm, light off."""
    set_leds(color="green", pattern="blink")
    walk(distance=0.8)
    leds_off()
