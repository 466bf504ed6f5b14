def q_look_confused_in_blue():
    """Glances around with a purple light (wrong: the light must be blue)."""
    set_light(color="purple")
    pan_head(angle=0.5)
    pan_head(angle=-0.5)
    look_forward()
    lights_off()
