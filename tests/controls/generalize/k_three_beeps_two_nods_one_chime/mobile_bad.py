def k_three_beeps_two_nods_one_chime():
    """Two beeps only (wrong count: three)."""
    for i in range(2):
        play_sound(sound="beep")
        wait(seconds=0.5)
    for i in range(2):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
    play_sound(sound="chime")
    wait(seconds=1.0)
