def n_nod_three_blink_white_after_each():
    """Quicker nods with set_body_pose back to level; a one-flash white blink after each."""
    for i in range(3):
        set_body_pose(pitch=0.25, speed_scale=0.9)
        set_body_pose(pitch=0.0, speed_scale=0.9)
        set_leds(color="white", pattern="blink", duration=0.5)
        wait(seconds=0.6)
