def c_cyan_while_going_two_metres(distance: float = 2.0):
    """Cyan on, go two metres, light off."""
    set_light(color="cyan", pattern="solid")
    move_forward(distance=distance, speed=0.5)
    lights_off()
