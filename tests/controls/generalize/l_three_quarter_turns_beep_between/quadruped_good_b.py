def l_three_quarter_turns_beep_between(quarter: float = 1.5708):
    """Slower turns; a short pause, then the beep, between each one."""
    for i in range(3):
        if i > 0:
            wait(seconds=0.3)
            play_sound(sound="beep")
            wait(seconds=0.4)
        rotate(angle=quarter, speed=0.6)
