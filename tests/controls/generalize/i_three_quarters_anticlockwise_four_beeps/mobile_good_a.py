def i_three_quarters_anticlockwise_four_beeps():
    """Three quarters of a turn to the left in one go, then four beeps half a second apart."""
    rotate(angle=1.5 * math.pi)
    for i in range(4):
        play_sound(sound="beep")
        wait(seconds=0.5)
