def o_two_nods_three_beeps_one_blue_flash(beep_gap: float = 0.6):
    """Fast shallow nods, then the beeps, then a blue flash switched off with leds_off."""
    for i in range(2):
        set_body_pose(pitch=0.25, speed_scale=1.0)
        set_body_pose(pitch=0.0, speed_scale=1.0)
    for i in range(3):
        play_sound(sound="beep")
        wait(seconds=beep_gap)
    set_leds(color="blue", brightness=0.8)
    wait(seconds=0.4)
    leds_off()
    wait(seconds=0.3)
