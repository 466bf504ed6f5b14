def o_two_nods_three_beeps_one_blue_flash():
    """Flashes blue first, then nods and beeps (wrong order: the flash comes last)."""
    set_leds(color="blue", duration=0.5)
    wait(seconds=0.8)
    for i in range(2):
        set_body_pose(pitch=0.3)
        set_body_pose(pitch=0.0)
    for i in range(3):
        play_sound(sound="beep")
        wait(seconds=0.5)
