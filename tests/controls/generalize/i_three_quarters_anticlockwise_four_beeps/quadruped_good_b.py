def i_three_quarters_anticlockwise_four_beeps():
    """A half turn and a quarter turn to the left, slowly, then four beeps a second apart."""
    rotate(angle=math.pi, speed=0.6)
    rotate(angle=math.pi / 2, speed=0.6)
    for i in range(4):
        play_sound(sound="beep")
        wait(seconds=1.0)
