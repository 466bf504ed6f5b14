def o_look_disappointed_lights_off():
    """Looks away a little and lets the head droop for a second and a half, without a sound or a light."""
    pan_head(angle=-0.3, speed=0.6)
    tilt_head(angle=0.45, speed=0.6)
    wait(seconds=1.5)
    look_forward(speed=0.6)
