def f_eighty_cm_blinking_green_no_sound():
    """A steady green (wrong: not blinking)."""
    set_light(color="green")
    move_forward(distance=0.8)
    lights_off()
