def j_inch_back_nod_just_once_dark():
    """Nods once and backs 0.3 m, but with the LEDs on (wrong: lights off)."""
    set_leds(color="white", brightness=0.5)
    walk(distance=-0.3, speed=0.2)
    set_body_pose(pitch=0.25)
    set_body_pose(pitch=0.0)
    leds_off()
