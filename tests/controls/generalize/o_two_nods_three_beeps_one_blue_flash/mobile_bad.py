def o_two_nods_three_beeps_one_blue_flash():
    """Swaps the numbers: three nods and two beeps (wrong: 2 nods, three beeps)."""
    for i in range(3):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
    for i in range(2):
        play_sound(sound="beep")
        wait(seconds=0.5)
    set_light(color="blue", duration=0.5)
    wait(seconds=0.8)
