def n_two_or_three_nods_then_green_1_5_s():
    """Two body-pitch nods, then green LEDs for 1.5 s."""
    for i in range(2):
        set_body_pose(pitch=0.3)
        stand()
    set_leds(color="green")
    wait(seconds=1.5)
    leds_off()
