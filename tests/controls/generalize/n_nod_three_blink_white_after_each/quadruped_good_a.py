def n_nod_three_blink_white_after_each():
    """Three body-pitch nods, each followed by one short white flash."""
    for i in range(3):
        set_body_pose(pitch=0.3)
        stand()
        set_leds(color="white", duration=0.3)
        wait(seconds=0.5)
