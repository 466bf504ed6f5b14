def o_two_nods_three_beeps_one_blue_flash():
    """Two body-pitch nods, three beeps, one blue flash of the LEDs."""
    for i in range(2):
        set_body_pose(pitch=0.3)
        set_body_pose(pitch=0.0)
    for i in range(3):
        play_sound(sound="beep")
        wait(seconds=0.5)
    set_leds(color="blue", duration=0.5)
    wait(seconds=0.8)
