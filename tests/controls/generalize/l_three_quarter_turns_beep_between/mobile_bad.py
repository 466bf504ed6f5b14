def l_three_quarter_turns_beep_between():
    """A beep after every one of the three turns (wrong: three beeps, not two in between)."""
    for i in range(3):
        rotate(angle=math.pi / 2)
        play_sound(sound="beep")
        wait(seconds=0.4)
