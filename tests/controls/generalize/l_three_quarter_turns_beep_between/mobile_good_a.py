def l_three_quarter_turns_beep_between():
    """Three quarter turns to the left, a beep after the first and after the second."""
    for i in range(3):
        rotate(angle=math.pi / 2)
        if i < 2:
            play_sound(sound="beep")
            wait(seconds=0.4)
