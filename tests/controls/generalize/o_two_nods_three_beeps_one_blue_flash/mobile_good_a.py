def o_two_nods_three_beeps_one_blue_flash():
    """Two nods, then three beeps half a second apart, then one half-second blue flash."""
    for i in range(2):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
    for i in range(3):
        play_sound(sound="beep")
        wait(seconds=0.5)
    set_light(color="blue", duration=0.5)
    wait(seconds=0.8)
