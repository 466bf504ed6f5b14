def l_three_quarter_turns_beep_between():
    """Turns to the right (wrong direction), with the beeps in between."""
    for i in range(3):
        rotate(angle=-math.pi / 2)
        if i < 2:
            play_sound(sound="beep")
            wait(seconds=0.4)
