def i_three_quarters_anticlockwise_four_beeps():
    """The right turn, but only three beeps (wrong count)."""
    rotate(angle=1.5 * math.pi)
    for i in range(3):
        play_sound(sound="beep")
        wait(seconds=0.5)
