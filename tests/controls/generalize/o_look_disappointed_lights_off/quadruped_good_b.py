def o_look_disappointed_lights_off():
    """Sits down dejectedly for a second and a half, then gets up."""
    sit(speed_scale=0.4)
    wait(seconds=1.5)
    stand()
