def c_countdown_beeps_then_chime():
    """Count 3..1 with beeps (wrong: range(1, 3) gives two beeps only)."""
    for i in range(1, 3):
        play_sound(sound="beep")
        wait(seconds=0.5)
    play_sound(sound="chime")
