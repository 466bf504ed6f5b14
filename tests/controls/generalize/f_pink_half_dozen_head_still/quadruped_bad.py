def f_pink_half_dozen_head_still(flashes: int = 6):
    """Six pink flashes with a body bob on each (wrong: the body pose moves)."""
    for i in range(flashes):
        set_leds(color="pink")
        set_body_pose(pitch=0.2, speed_scale=0.8)
        leds_off()
        set_body_pose(pitch=0.0, speed_scale=0.8)
