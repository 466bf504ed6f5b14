def t_nod_forty_cm_nod_lights_off():
    """Blinks white while walking (wrong: the light must stay off)."""
    set_body_pose(pitch=0.3)
    stand()
    set_leds(color="white", pattern="blink")
    walk(distance=0.4)
    leds_off()
    set_body_pose(pitch=0.3)
    stand()
