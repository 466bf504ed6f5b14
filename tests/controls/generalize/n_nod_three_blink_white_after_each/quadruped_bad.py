def n_nod_three_blink_white_after_each():
    """Flashes at the start of each nod, while going down (wrong: after each nod)."""
    for i in range(3):
        set_leds(color="white", duration=0.3)
        set_body_pose(pitch=0.3)
        stand()
        wait(seconds=0.3)
