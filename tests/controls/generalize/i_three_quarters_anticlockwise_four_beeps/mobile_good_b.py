def i_three_quarters_anticlockwise_four_beeps(beeps: int = 4):
    """A slower left turn in three quarter-turn steps, a pause, then four quick beeps."""
    for i in range(3):
        rotate(angle=math.pi / 2, speed=0.8)
    wait(seconds=0.5)
    for i in range(beeps):
        play_sound(sound="beep")
        wait(seconds=0.35)
