def n_nod_three_blink_white_after_each():
    """Slower, deeper nods; a white light switched on and off by hand after each."""
    for i in range(3):
        tilt_head(angle=0.4, speed=1.0)
        look_forward(speed=1.0)
        set_light(color="white", brightness=0.8)
        wait(seconds=0.4)
        lights_off()
        wait(seconds=0.3)
