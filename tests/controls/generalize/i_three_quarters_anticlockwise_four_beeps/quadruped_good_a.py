def i_three_quarters_anticlockwise_four_beeps():
    """Turn 270 degrees to the left on the spot, then beep four times."""
    rotate(angle=math.radians(270))
    for i in range(4):
        play_sound(sound="beep")
        wait(seconds=0.5)
