def f_eighty_cm_blinking_green_no_sound():
    """Blink green, go 80 cm, light off."""
    set_light(color="green", pattern="blink")
    move_forward(distance=0.8)
    lights_off()
